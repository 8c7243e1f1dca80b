"""Expansion into the IR: generators, definitions, recursion, materials, params, limits."""
import numpy as np
import pytest

import gencompile
from gencompile import ir
from gencompile.diagnostics import LimitError
from gencompile.limits import Limits


def build(text, params=None, limits=Limits()):
    return gencompile.build(gencompile.load_string(text, "t.yaml"), params, limits)


def test_range_gives_povrays_count_for_a_le_loop():
    s = build("objects:\n  - repeat: {t: {from: 0, to: 2, step: 0.0001}}\n"
              "    sphere: {center: [t, 0, 0], radius: 0.01}\n")
    (inst,) = s.objects
    assert isinstance(inst, ir.InstanceSet) and inst.count == 20001
    assert inst.template.center.shape == (20001, 3)
    assert inst.template.center[-1, 0] == pytest.approx(2.0)
    # values are start + i*step, not accumulated
    assert inst.template.center[12345, 0] == 12345 * 0.0001


@pytest.mark.parametrize("spec, n", [
    ("{from: 0, to: 1, step: 0.1}", 11), ("{from: 0, to: 2, step: 0.001}", 2001),
    ("{from: 1, to: 0, step: -0.25}", 5), ("{from: 0, to: 1, count: 7}", 7),
    ("[1, 2, 5]", 3), ("{from: 1, to: 0}", 0),
])
def test_range_forms(spec, n):
    s = build(f"objects:\n  - repeat: {{t: {spec}}}\n    sphere: {{center: [t, 0, 0], radius: 1}}\n")
    assert sum(o.count for o in s.objects) == n


def test_nested_generators_product_and_ragged():
    s = build("objects:\n  - repeat: {i: {from: 0, to: 3}, j: {from: 0, to: i}}\n"
              "    sphere: {center: [i, j, 0], radius: 0.1}\n")
    (inst,) = s.objects
    assert inst.count == 1 + 2 + 3 + 4
    pairs = {tuple(p[:2]) for p in inst.template.center}
    assert pairs == {(i, j) for i in range(4) for j in range(i + 1)}


def test_generator_inside_csg_and_two_generators_in_one_union():
    s = build("objects:\n  - union:\n"
              "      - repeat: {t: {from: 0, to: 1, count: 5}}\n"
              "        sphere: {center: [t, 0, 0], radius: 0.1}\n"
              "      - repeat: {c: {from: 0, to: 1, count: 3}}\n"
              "        cone: {base: [c, 1, 0], base_radius: 0, cap: [0, 0, 0], cap_radius: 0.1}\n")
    (u,) = s.objects
    assert [type(c).__name__ for c in u.children] == ["InstanceSet", "InstanceSet"]
    assert [c.count for c in u.children] == [5, 3]


def test_generator_with_nested_generator_in_its_body_expands_per_value():
    s = build("objects:\n  - repeat: {i: {from: 0, to: 2}}\n    union:\n"
              "      - repeat: {j: {from: 0, to: i}}\n"
              "        sphere: {center: [i, j, 0], radius: 0.1}\n")
    assert len(s.objects) == 3
    assert [u.children[0].count for u in s.objects] == [1, 2, 3]


def test_recursive_template_makes_five_to_the_n_leaves():
    src = open("examples/thesis/fig18.yaml").read()
    for depth, leaves in ((1, 5), (3, 125)):
        s = build(src, {"depth": str(depth)})
        uses = []
        stack = list(s.objects)
        while stack:
            n = stack.pop()
            if isinstance(n, ir.Use):
                uses.append(n)
            elif isinstance(n, ir.CSG):
                stack.extend(n.children)
        assert len(uses) == leaves
        # the leaf definition is expanded once and shared by every use
        assert len({id(u.definition) for u in uses}) == 1
        assert [d.name for d in s.definitions] == ["pyramid"]


def test_set_overrides_params_and_later_params_see_them():
    s = build("params: {s: 2, r: s*2}\nobjects:\n  - sphere: {radius: r}\n", {"s": "5"})
    assert float(s.objects[0].radius) == 10
    assert s.params == {"s": 5.0, "r": 10.0}


def test_materials_as_data():
    s = build("objects:\n  - sphere: {radius: 1}\n    material: Chrome_Metal\n"
              "  - sphere: {radius: 1}\n    material: {base: Chrome_Metal, pigment: Red}\n"
              "  - sphere: {radius: 1}\n    material: T_Chrome_5E\n")
    chrome, red_chrome, t5e = (o.material for o in s.objects)
    assert chrome.library == "Chrome_Metal" and chrome.finish.reflection == 0.15
    assert np.allclose(chrome.pigment.color.rgb, 0.658824)
    assert red_chrome.overrides == ("pigment",) and red_chrome.pigment.color.name == "Red"
    assert red_chrome.finish.brilliance == 8
    assert t5e.finish.library == "F_MetalE" and t5e.finish.metallic and t5e.finish.reflection == 0.8


def test_texture_inheritance_is_left_to_members_without_their_own():
    s = build("objects:\n  - union:\n      - sphere: {radius: 1}\n"
              "      - sphere: {radius: 1}\n        material: Red\n    material: Blue\n")
    (u,) = s.objects
    assert u.material.pigment.color.name == "Blue"
    assert u.children[0].material is None
    assert u.children[1].material.pigment.color.name == "Red"


def test_per_instance_colour_is_batched():
    s = build("objects:\n  - repeat: {t: {from: 0, to: 1, count: 4}}\n"
              "    sphere: {radius: 0.1}\n    material: {pigment: '[t, 0, 1 - t]'}\n")
    rgb = s.objects[0].template.material.pigment.color.rgb
    assert rgb.shape == (4, 3) and rgb[3].tolist() == [1, 0, 0]


def test_per_instance_condition_goes_per_value():
    s = build("objects:\n  - repeat: {t: {from: 0, to: 9}}\n    if: t % 3 == 0\n"
              "    then: {sphere: {center: [t, 0, 0], radius: 0.1}}\n")
    assert [float(o.center[0]) for o in s.objects] == [0, 3, 6, 9]


def test_limits_are_hit_before_the_memory_is_spent():
    with pytest.raises(LimitError, match="10000000000 values"):
        build("objects:\n  - repeat: {i: {from: 1, to: 1e5}, j: {from: 1, to: 1e5}}\n"
              "    sphere: {radius: 1}\n")
    with pytest.raises(LimitError, match="template calls"):
        build("define:\n  t:\n    params: [n]\n    union:\n" +
              "".join("      - t: {n: n + 1}\n" for _ in range(5)) +
              "objects:\n  - t: {n: 0}\n", limits=Limits(max_calls=1000))
    with pytest.raises(LimitError, match="more than the limit of 100 objects"):
        build("objects:\n  - repeat: {i: {from: 1, to: 200}}\n    sphere: {radius: 1}\n",
              limits=Limits(max_instances=100))
