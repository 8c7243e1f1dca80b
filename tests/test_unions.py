"""compiler/unions.py: the fast union strategies give the same solid as one plain union."""
import math

import manifold3d as m3d
import numpy as np
import pytest

import gencompile
from gencompile import unions
from gencompile.mesh import Evaluator, Quality, print_solids


def curve_spheres(n, r=0.05, turns=3.0):
    """Spheres along a curve that crosses itself (a 1:2 Lissajous figure in xy)."""
    t = np.linspace(0, 2 * math.pi * turns / 3, n)
    pts = np.c_[np.sin(t), np.sin(2 * t), 0.1 * np.cos(3 * t)]
    unit = m3d.Manifold.sphere(r, 8)
    return [unit.translate(tuple(p)) for p in pts]


def flat_union(pieces):
    return m3d.Manifold.batch_boolean(pieces, m3d.OpType.Add)


def test_colours_hold_pairwise_disjoint_boxes():
    rng = np.random.default_rng(7)
    lo = rng.random((300, 3)) * 10
    boxes = np.c_[lo, lo + rng.random((300, 3)) * 2]
    colour = unions.colour_disjoint(boxes)
    for c in np.unique(colour):
        b = boxes[colour == c]
        meet = np.all((b[:, None, :3] <= b[None, :, 3:]) & (b[None, :, :3] <= b[:, None, 3:]),
                      axis=2)
        assert meet.sum() == len(b)           # each box meets only itself
    assert colour.max() >= 1                  # these boxes do overlap


def test_a_self_crossing_chain_unions_to_the_plain_union():
    pieces = curve_spheres(1500)
    assert unions.is_dense_chain(pieces)
    parts = unions.chain_parts(pieces, group=16)
    assert 2 <= len(parts) < 20
    assert all(p.status() == m3d.Error.NoError for p in parts)
    ours = unions.union_all(parts)
    ref = flat_union(pieces)
    assert ours.status() == m3d.Error.NoError
    assert ours.volume() == pytest.approx(ref.volume(), rel=1e-9)
    assert ours.surface_area() == pytest.approx(ref.surface_area(), rel=1e-9)
    assert ours.genus() == ref.genus() and len(ours.decompose()) == len(ref.decompose())


def test_touching_pieces_are_not_a_dense_chain():
    cube = m3d.Manifold.cube((1, 1, 1))
    row = [cube.translate((float(k), 0, 0)) for k in range(100)]
    assert not unions.is_dense_chain(row)
    assert not unions.is_dense_chain(curve_spheres(40))      # too few to bother


def test_long_triangles_next_to_a_dense_part_are_refined_then_simplified():
    dense = m3d.Manifold.sphere(1.0, 512)
    assert dense.num_tri() >= unions.DENSE_TRIANGLES
    needle = m3d.Manifold.cylinder(4.0, 0.0, 0.05, 8).translate((0.3, 0.2, -2.0))
    ours = unions.union_all([dense, needle])
    ref = dense + needle
    assert ours.status() == m3d.Error.NoError
    assert ours.volume() == pytest.approx(ref.volume(), rel=1e-9)
    assert ours.genus() == ref.genus()
    # the refinement's extra vertices on the needle's flat faces are gone again
    assert ours.num_tri() <= ref.num_tri() * 1.01
    assert needle.refine_to_length(unions.EDGE_FACTOR * unions._typical_edge(dense)).num_tri() \
        > 4 * needle.num_tri()                # and there was something to refine


FIG14_SMALL = """
define:
  curve:
    params: [t]
    sphere: {center: [sin(t*pi)*sin(t*pi*2), sin(t*4*pi), sin(t*2*pi)], radius: 0.01}
objects:
  - union:
      - repeat: {t: {from: 0, to: 2, step: 0.001}}
        curve: {t: t}
      - repeat: {c: {from: 0, to: 2, step: 0.1}}
        cone:
          base: [sin(c*pi)*sin(c*pi*2), sin(c*4*pi), sin(c*2*pi)]
          base_radius: 0
          cap: [0, 0.1, 0]
          cap_radius: 0.01
"""


def test_a_fig14_like_solid_equals_the_plain_two_step_union(monkeypatch):
    """fig14 with a tenth of its spheres and cones, the dense path forced at this size:
    the same volume, area and topology as spheres unioned, cones unioned, then both
    (the primitives are the Evaluator's; only the order of the booleans differs)."""
    monkeypatch.setattr(unions, "DENSE_TRIANGLES", 20_000)
    scene = gencompile.build(gencompile.load_string(FIG14_SMALL, "fig14_small.yaml"))
    (ours,) = print_solids(scene, Quality(segments=8)).solids
    ours = ours.manifold
    ev = Evaluator(scene, Quality(segments=8))

    def pieces(n):
        return [ev.solid(n.template, k) for k in range(n.count)]
    spheres, cones = scene.objects[0].children
    ref = flat_union([flat_union(pieces(spheres)), flat_union(pieces(cones))])
    assert ours.status() == m3d.Error.NoError
    assert ours.volume() == pytest.approx(ref.volume(), rel=1e-9)
    assert ours.surface_area() == pytest.approx(ref.surface_area(), rel=1e-9)
    assert ours.genus() == ref.genus() and len(ours.decompose()) == len(ref.decompose())
    assert ours.num_tri() <= ref.num_tri() * 1.01
