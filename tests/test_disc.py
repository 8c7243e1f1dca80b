"""`disc`, the kind added through the registry: SDL, checks, generators, mesh policy."""
import pytest

import gencompile
from gencompile import ir
from gencompile.diagnostics import GenCompileError

HEAD = "camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\nobjects:\n"


def doc(body):
    return gencompile.load_string(HEAD + body, "d.yaml")


def test_disc_is_povrays_disc():
    sdl = gencompile.compile(doc("  - disc: {center: [0, 1, 0], normal: y, radius: 2, "
                                 "hole_radius: 0.5}\n"))
    assert "disc { <0, 1, 0>, <0, 1, 0>, 2, 0.5 }" in sdl
    sdl = gencompile.compile(doc("  - disc: {radius: 1}\n"))     # centre origin, facing y
    assert "disc { <0, 0, 0>, <0, 1, 0>, 1 }" in sdl


def test_discs_in_a_generator_are_one_instance_set():
    scene = gencompile.build(doc("  - repeat: {k: {from: 1, to: 3}}\n"
                                 "    disc: {center: [k, 0, 0], normal: z, radius: 0.1*k}\n"))
    (inst,) = scene.objects
    assert isinstance(inst, ir.InstanceSet) and isinstance(inst.template, ir.Disc)
    assert inst.template.radius.tolist() == pytest.approx([0.1, 0.2, 0.3])
    sdl = gencompile.compile(doc("  - repeat: {k: {from: 1, to: 3}}\n"
                                 "    disc: {center: [k, 0, 0], normal: z, radius: 0.1*k}\n"))
    assert "disc { <3, 0, 0>, <0, 0, 1>, 0.3 }" in sdl


@pytest.mark.parametrize("body, message, where", [
    ("  - disc: {normal: [0, 0, 0], radius: 1}\n", "a disc's normal cannot be the zero vector",
     "d.yaml:3:20"),
    ("  - disc: {radius: 1, hole_radius: 1}\n",
     "a disc's hole_radius is >= 0 and smaller than its radius", "d.yaml:3:36"),
    ("  - disc: {radius: -1}\n", "the radius must be positive", "d.yaml:3:20"),
    ("  - disc: {center: 0}\n", "missing key 'radius' in disc", "d.yaml:3:11"),
])
def test_disc_errors_at_their_line(body, message, where):
    with pytest.raises(GenCompileError) as e:
        gencompile.compile(doc(body))
    assert e.value.message == message
    assert f"{e.value.span.file}:{e.value.span.line}:{e.value.span.column}" == where


def test_a_disc_has_no_finite_mesh():
    body = ("  - disc: {radius: 1}\n"
            "  - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}\n")
    result = gencompile.compile_result(doc(body), "stl")
    assert [w.message for w in result.warnings] == [
        "a disc is infinitely thin and has no finite solid mesh; it is left out"]
    assert result.warnings[0].span.line == 3
    assert len(result.output) == 84 + 50 * 12               # the box alone: 12 triangles
    with pytest.raises(GenCompileError, match="infinitely thin"):
        gencompile.compile(doc(body), "stl", options={"strict": True})
    glb = gencompile.compile_result(doc(body), "glb")
    assert [w.message for w in glb.warnings] == [w.message for w in result.warnings]
