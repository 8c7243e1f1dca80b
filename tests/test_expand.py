"""Expansion into the IR: generators, definitions, recursion, materials, params, limits."""
import numpy as np
import pytest

import gencompile
from gencompile import ir
from gencompile.diagnostics import GenCompileError, LimitError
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


def test_generator_nested_inside_a_union_in_a_generator_is_one_set():
    s = build("objects:\n  - repeat: {i: {from: 0, to: 2}}\n    union:\n"
              "      - repeat: {j: {from: 0, to: i}}\n"
              "        sphere: {center: [i, j, 0], radius: 0.1}\n"
              "    translate: [0, 0, i]\n")
    (inst,) = s.objects
    assert inst.count == 6
    (t,) = inst.template.transforms
    # the union's per-i translate reaches each of its instances
    assert {(c[0], c[1], z) for c, z in zip(inst.template.center, t.value[:, 2])} == \
        {(i, j, i) for i in range(3) for j in range(i + 1)}


def test_what_cannot_be_batched_is_expanded_per_value():
    # An intersection over a generator of i+1 members differs per i: one node per value.
    s = build("objects:\n  - repeat: {i: {from: 0, to: 2}}\n    intersection:\n"
              "      - box: {corner1: -1, corner2: 1}\n"
              "      - repeat: {j: {from: 0, to: i}}\n"
              "        sphere: {center: [j, 0, 0], radius: 1}\n")
    assert [type(o).__name__ for o in s.objects] == ["CSG"] * 3
    assert [o.children[1].count for o in s.objects] == [1, 2, 3]


def test_recursive_template_is_one_instance_set_of_five_to_the_n_leaves():
    src = open("examples/thesis/fig18.yaml").read()
    for depth, leaves in ((1, 5), (3, 125), (6, 15625)):
        s = build(src, {"depth": str(depth)})
        top = s.objects[1]
        assert isinstance(top, ir.CSG) and top.material.library == "T_Chrome_5E"
        (inst,) = top.children
        assert isinstance(inst, ir.InstanceSet) and inst.count == leaves
        # the leaf definition is expanded once and shared by every instance
        assert isinstance(inst.template, ir.Use) and inst.template.definition.name == "pyramid"
        assert [d.name for d in s.definitions] == ["pyramid"]
        scale, translate = inst.template.transforms
        assert np.allclose(scale.value, 1.5 * 4 / 2 ** depth)
        # leaves are distinct places: the centres of the pyramid's corner copies
        assert len(np.unique(translate.value.round(9), axis=0)) == leaves


def test_batched_and_per_call_recursion_agree():
    # The same recursion, written so that it cannot be batched (a call with a modifier
    # is not grouped), gives the same leaves.
    text = ("define:\n  t:\n    params: [c, n]\n    if: n > 0\n    then:\n      union:\n"
            "        - t: {c: c + x, n: n - 1}\n        - t: {c: c - x, n: n - 1}\n"
            "          {extra}\n"
            "    else:\n      sphere: {center: c, radius: 0.1}\n"
            "objects:\n  - t: {c: [0, 0, 0], n: 4}\n")
    def centres(scene):
        out, stack = [], list(scene.objects)
        while stack:
            n = stack.pop()
            if isinstance(n, ir.CSG):
                stack.extend(n.children)
            elif isinstance(n, ir.InstanceSet):
                out.extend(map(tuple, np.broadcast_to(n.template.center, (n.count, 3))))
            else:
                out.append(tuple(n.center))
        return sorted(out)
    batched = build(text.replace("{extra}", ""))
    per_call = build(text.replace("{extra}", "translate: [0, 0, 0]"))
    assert centres(batched) == centres(per_call)
    assert len(centres(batched)) == 16


def test_set_overrides_params_and_later_params_see_them():
    s = build("params: {s: 2, r: s*2}\nobjects:\n  - sphere: {radius: r}\n", {"s": "5"})
    assert float(s.objects[0].radius) == 10
    assert s.params == {"s": 5.0, "r": 10.0}


def test_params_with_a_range_take_their_value_and_set_overrides_them():
    text = ("params: {fx: {value: 3, min: 1, max: 12, step: 1}, r: fx/2}\n"
            "objects:\n  - sphere: {radius: r}\n")
    assert build(text).params == {"fx": 3.0, "r": 1.5}
    assert build(text, {"fx": "8"}).params == {"fx": 8.0, "r": 4.0}


@pytest.mark.parametrize("params, message, col", [
    ("{fx: {value: 3, min: 12, max: 1}}", "param 'fx': min must be less than max", 38),
    ("{fx: {value: 3, mn: 1}}", "unknown key 'mn' in fx (did you mean 'min'?)", 24),
    ("{fx: {min: 1}}", "missing key 'value' in fx", 13),
])
def test_bad_param_ranges_are_errors_at_their_line(params, message, col):
    with pytest.raises(GenCompileError) as e:
        build(f"params: {params}\nobjects: []\n")
    assert e.value.message == message
    assert (e.value.span.line, e.value.span.column) == (1, col + 1)


def test_materials_as_data():
    s = build("objects:\n  - sphere: {radius: 1}\n    material: Chrome_Metal\n"
              "  - sphere: {radius: 1}\n    material: {base: Chrome_Metal, pigment: Red}\n"
              "  - sphere: {radius: 1}\n    material: T_Chrome_5E\n")
    chrome, red_chrome, t5e = (o.material for o in s.objects)
    assert chrome.library == "Chrome_Metal" and chrome.finish.reflection == 0.15
    assert np.allclose(chrome.pigment.color.rgb, 0.658824)
    assert red_chrome.overrides == ("pigment",) and red_chrome.pigment.color.name == "Red"
    assert red_chrome.finish.brilliance == 8
    # metals.inc's values, from the library data (the finish is inlined there, by value)
    assert t5e.library == "T_Chrome_5E" and t5e.finish.metallic and t5e.finish.reflection == 0.8
    assert t5e.finish.brilliance == 6 and np.isclose(t5e.finish.roughness, 1 / 120)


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


def test_per_instance_condition_splits_the_batch():
    s = build("objects:\n  - repeat: {t: {from: 0, to: 9}}\n    if: t % 3 == 0\n"
              "    then: {sphere: {center: [t, 0, 0], radius: 0.1}}\n"
              "    else: {box: {corner1: [t, 0, 0], corner2: [t, 1, 1]}}\n")
    spheres, boxes = s.objects
    assert spheres.template.center[:, 0].tolist() == [0, 3, 6, 9]
    assert boxes.template.corner1[:, 0].tolist() == [1, 2, 4, 5, 7, 8]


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


def test_a_yaml_list_is_a_vector_in_params_materials_and_template_args():
    s = build("params: {c: [1, 0, '2*2'], k: [0.5, 0.25, 1]}\n"
              "define:\n  dot: {params: [p, q], sphere: {center: p + q, radius: 1}}\n"
              "objects:\n  - sphere: {center: c, radius: 1}\n    material: [1, 0, 0]\n"
              "  - dot: {p: [1, 2, 3], q: k}\n"
              "    material: {pigment: {pattern: bozo, color_map: [[0, [1, 0, 0]], [1, k]]}}\n")
    a, b = s.objects
    assert a.center.tolist() == [1, 0, 4]
    assert a.material.pigment.color.rgb.tolist() == [1, 0, 0]
    assert b.center.tolist() == [1.5, 2.25, 4]
    assert b.material.pigment.color_map[1][1].rgb.tolist() == [0.5, 0.25, 1]
    with pytest.raises(gencompile.GenCompileError, match="gives a list of 2 items"):
        build("define:\n  dot: {params: [p], sphere: {center: p, radius: 1}}\n"
              "objects:\n  - dot: {p: [1, 2]}\n")


def test_per_instance_finish_values_are_columns_not_a_python_loop():
    s = build("params: {N: 1000}\nobjects:\n  - repeat: {t: {from: 1, to: N}}\n"
              "    sphere: {radius: 0.3, center: [t, 0, 0]}\n"
              "    material: {pigment: Red, finish: {ambient: t/N, phong: 0.5}}\n")
    (inst,) = s.objects
    assert isinstance(inst, ir.InstanceSet) and inst.count == 1000
    fin = inst.template.material.finish
    assert fin.ambient.shape == (1000,) and fin.ambient[-1] == 1 and fin.phong == 0.5
