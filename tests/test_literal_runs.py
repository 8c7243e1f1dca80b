"""Runs of literal objects are expanded over arrays and give the same bytes as one by one.

A scene written out object by object (a point cloud, another program's export) is
expanded as instance sets (gencompile.expand.runs); the SDL writer writes them exactly as
it writes the objects one by one, and the other backends get the members back. Each
case compares the output of the fast path with the object-by-object path
(`vectorise=False`, which also expands runs member by member) byte for byte, and checks
that the fast path was taken.
"""
import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gencompile
from gencompile import backends, ir
from gencompile.diagnostics import GenCompileError
from gencompile.expand import expand
from gencompile.expand.runs import MIN_RUN
from gencompile.result import Result
from gencompile.schema import validate

HEADER = "camera: {location: [0, 2, -10], look_at: [0, 0, 0]}\nlights: [{location: [5, 9, -9]}]\n"


def outputs(text: str, target: str = "pov"):
    """(fast output, one-by-one output, fast scene) of scene text."""
    doc = gencompile.load_string(text, "runs.yaml")
    validate(doc)
    fast = expand(doc)
    slow = expand(doc, vectorise=False)
    return (backends.emit(target, fast, {}, Result()), backends.emit(target, slow, {}, Result()),
            fast)


def literal_sets(scene) -> list:
    found = []

    def walk(n):
        if isinstance(n, ir.InstanceSet):
            if n.literal is not None:
                found.append(n)
            walk(n.template)
        elif isinstance(n, ir.CSG):
            for c in n.children:
                walk(c)
    for o in scene.objects:
        walk(o)
    for d in scene.definitions:
        walk(d.body)
    return found


def spheres(n, fmt="  - sphere: {{radius: 0.4, center: [{x}, {y}, 0]}}\n    material: "
                   "{{pigment: [{r}, 0.5, 0.25]}}\n"):
    return "".join(fmt.format(x=i % 17, y=i // 17, r=round(i / n, 3)) for i in range(n))


def test_coloured_spheres_are_one_instance_set_with_the_same_sdl():
    fast, slow, scene = outputs(HEADER + "objects:\n" + spheres(200))
    assert fast == slow
    (run,) = literal_sets(scene)
    assert run.count == 200 and len(scene.objects) == 1
    assert "// objects[199] (line " in fast


def test_a_run_inside_a_union_and_a_definition():
    body = "".join(f"      - box: {{corner1: [{i}, 0, 0], corner2: [{i + 0.5}, 1, {i % 3 + 1}]}}\n"
                   for i in range(40))
    text = (HEADER + "define:\n  wall:\n    union:\n" + body.replace("      ", "      ")
            + "objects:\n  - wall: {}\n  - union:\n" + body.replace("      -", "      -")
            + "    material: Red\n    translate: [0, 2, 0]\n")
    fast, slow, scene = outputs(text)
    assert fast == slow
    assert len(literal_sets(scene)) == 2


def test_members_whose_text_is_too_long_for_one_line_are_written_as_blocks():
    # Widths straddle the one-line limit: long numbers in some members only.
    rows = "".join(f"  - cylinder: {{base: [{x}, 0, 0], cap: [{x}, 1, 0], radius: 0.1}}\n"
                   f"    rotate: [0, {x}, 0]\n    material: {{pigment: [0.5, 0.5, 0.5]}}\n"
                   for x in [1, 2.123456789, 3, -0.000123456, 123456.789, 7] * 5)
    fast, slow, scene = outputs(HEADER + "objects:\n" + rows)
    assert fast == slow
    assert literal_sets(scene)
    lines = fast.splitlines()
    assert any(ln.startswith("cylinder {") and ln.endswith("}") for ln in lines)   # one line
    assert "cylinder {" in lines                                                    # a block


def test_a_different_member_breaks_the_run_and_short_runs_stay_objects():
    text = (HEADER + "objects:\n" + spheres(30) + "  - sphere: {radius: 2, center: [0, 0, 0]}\n"
            "    name: big\n" + spheres(MIN_RUN - 1) + "  - torus: {major: 2, minor: 0.5}\n")
    fast, slow, scene = outputs(text)
    assert fast == slow
    assert [r.count for r in literal_sets(scene)] == [30]
    assert len(scene.objects) == 1 + 1 + (MIN_RUN - 1) + 1


@pytest.mark.parametrize("target", ["stl", "obj", "glb"])
def test_mesh_targets_get_the_members_back(target):
    text = HEADER + "objects:\n" + spheres(24)
    fast, slow, scene = outputs(text, target)
    assert literal_sets(scene)
    assert fast == slow


def errors(text: str) -> list:
    """The diagnostic of scene text, from the fast path and from the one-by-one path."""
    doc = gencompile.load_string(text, "runs.yaml")
    validate(doc)
    messages = []
    for vectorise in (True, False):
        with pytest.raises(GenCompileError) as e:
            expand(doc, vectorise=vectorise)
        messages.append(e.value.format(text))
    return messages


def test_an_error_in_a_member_is_reported_where_it_is():
    rows = spheres(50).splitlines(keepends=True)
    rows[2 * 37] = rows[2 * 37].replace("radius: 0.4", "radius: -1")
    messages = errors(HEADER + "objects:\n" + "".join(rows))
    assert messages[0] == messages[1]
    assert f"runs.yaml:{3 + 2 * 37 + 1}:" in messages[0]


def test_a_transform_that_underflows_in_a_member_is_reported_at_that_member():
    rows = [f"  - sphere: {{radius: 1, center: [{i}, 0, 0]}}\n    scale: 0.5\n" for i in range(30)]
    rows[21] = rows[21].replace("scale: 0.5", "scale: 1.0e-301")
    messages = errors(HEADER + "objects:\n" + "".join(rows))
    assert messages[0] == messages[1]
    assert f"runs.yaml:{3 + 2 * 21 + 2}:" in messages[0], messages[0]


numbers = st.one_of(st.integers(-10**6, 10**6), st.floats(-1e9, 1e9, allow_nan=False),
                    st.sampled_from([0.0, -0.0, 1e-13, -1e-13, 5e-324, 0.1, 1 / 3, 123456789.0]))


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(st.lists(st.tuples(numbers, numbers, numbers, st.floats(0.01, 1e6)), min_size=MIN_RUN,
                max_size=40),
       st.booleans())
def test_random_numbers_give_the_same_sdl(rows, with_scale):
    objects = [dict({"sphere": {"radius": r, "center": [x, y, z]}},
                    **({"scale": [1, r, 1]} if with_scale else {})) for x, y, z, r in rows]
    body = yaml.safe_dump({"objects": objects}, default_flow_style=None, sort_keys=False)
    fast, slow, scene = outputs(HEADER + body)
    assert fast == slow
    assert literal_sets(scene)


def test_identical_members_and_numbers_that_do_not_vary():
    text = HEADER + "objects:\n" + "  - sphere: {radius: 1, center: [1, 2, 3]}\n" * 20
    fast, slow, scene = outputs(text)
    assert fast == slow
    assert literal_sets(scene)[0].count == 20
    assert np.ndim(literal_sets(scene)[0].template.radius) == 0
