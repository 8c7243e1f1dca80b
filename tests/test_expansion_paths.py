"""Batched and per-member expansion of random generative scenes give the same primitives.

A generator (or a union's sibling calls of one template) is expanded once over arrays;
the per-member fallback expands it value by value. Both must describe the same solids:
each leaf primitive with its fields, its world transform, its effective material and
the non-union CSG operations above it.
"""
import numpy as np
from hypothesis import HealthCheck, given, settings

import gencompile
from gencompile import ir
from gencompile.expand import expand
from gencompile.schema import validate

import strategies as S

SETTINGS = settings(max_examples=120, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


SCALAR_FIELDS = dict.fromkeys(("radius", "base_radius", "cap_radius", "major", "minor",
                               "distance", "open"), 0)


def _round(a):
    return tuple(np.round(np.asarray(a, dtype=float).ravel(), 9).tolist())


def _at(a, k, rank):
    a = np.asarray(a, dtype=float) if not isinstance(a, bool) else a
    if k is None or np.ndim(a) <= rank:
        return a
    return a[k if len(a) > 1 else 0]          # a column of one broadcasts


def _matrix(node, k):
    m = np.eye(4)
    for t in node.transforms:
        v = _at(t.value, k, 2 if t.op == "matrix" else 1)
        m = ir.transform_matrix(ir.Transform(t.op, v)) @ m
    return m


def _material(m, k):
    if m is None:
        return None
    p, f = m.pigment, m.finish
    pig = None if p is None else (
        p.pattern, _round(_at(p.color.rgb, k, 1)) if p.color is not None else None,
        tuple((pos, _round(_at(c.rgb, k, 1))) for pos, c in p.color_map))
    fin = None if f is None else tuple(getattr(f, n) for n in ir.Finish.FIELDS)
    return (m.library, pig, fin, m.overrides)


def leaves(nodes) -> list:
    """Every leaf primitive as a comparable tuple."""
    out = []

    def walk(n, world, mat, flags, chain, k):
        flags = (flags[0] or n.hollow, flags[1] or n.no_shadow)   # a group's flags hold inside
        if isinstance(n, ir.InstanceSet):
            inner = world @ _matrix(n, None)
            own = n.material if n.material is not None else mat
            for i in range(n.count):
                walk(n.template, inner, own, flags, chain, i)
            return
        world = world @ _matrix(n, k)
        own = n.material if n.material is not None else mat
        if isinstance(n, ir.Use):
            walk(n.definition.body, world, own, flags, chain, None)
        elif isinstance(n, ir.CSG):
            for j, c in enumerate(n.children):
                step = () if n.op == "union" else ((n.op, j if n.op != "difference" else j > 0),)
                walk(c, world, own, flags, chain + step, k)
        else:
            fields = tuple((name, _round(_at(value, k, SCALAR_FIELDS.get(name, 1))))
                           for name, value in sorted(vars(n).items()) if name not in
                           ("span", "material", "transforms", "name", "hollow", "no_shadow",
                            "clipped_by", "bounded_by", "photons", "tessellation"))
            out.append((type(n).__name__, fields, _round(world), _material(own, k), flags, chain,
                        n.tessellation))

    for n in nodes:
        walk(n, np.eye(4), None, (False, False), (), None)
    return sorted(out, key=repr)


def _both(text):
    doc = gencompile.load_string(text, "paths.yaml")
    validate(doc)
    return expand(doc), expand(doc, vectorise=False)


@SETTINGS
@given(S.generative_scenes)
def test_batched_and_per_member_expansion_agree(scene):
    batched, each = _both(S.scene_text(scene))
    assert not any(isinstance(o, ir.InstanceSet) for o in _all_nodes(each.objects))
    assert leaves(batched.objects) == leaves(each.objects)


def _all_nodes(nodes):
    for n in nodes:
        yield n
        if isinstance(n, ir.CSG):
            yield from _all_nodes(n.children)


def test_a_generator_really_is_batched():
    text = S.scene_text({"objects": [{"repeat": {"t": {"from": 0, "to": 1, "count": 4}},
                                      "sphere": {"center": "[t, 0, 0]", "radius": 0.5}}]})
    batched, each = _both(text)
    assert [type(o).__name__ for o in batched.objects] == ["InstanceSet"]
    assert [type(o).__name__ for o in each.objects] == ["Sphere"] * 4
    assert leaves(batched.objects) == leaves(each.objects)
