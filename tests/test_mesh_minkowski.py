"""The Minkowski sum of non-convex solids by exact convex decomposition (mesh/convex.py),
checked by invariants against manifold3d's own `minkowski_sum`: volume, genus, the
symmetric difference, validity; the fallback over the piece cap; the same bytes twice."""
import numpy as np
import pytest

import gencompile
from gencompile.mesh import Quality, convex, print_solids
from gencompile.mesh.builders import m3d

from conftest import ROOT

M = m3d.Manifold


def box(lo, hi):
    return M.cube(tuple(np.subtract(hi, lo))).translate(tuple(lo))


def ell():
    return box((0, 0, 0), (4, 1, 1)) + box((0, 0, 0), (1, 3, 1))


def frame():
    return M.cube((30, 30, 6), True) - M.cube((20, 20, 10), True)


# (non-convex operand, other operand, pieces of the first, pieces of the second), made in
# each test: a Manifold kept in a module global outlives manifold3d at the worker's exit
# (nanobind then reports it leaked)
CASES = {
    "frame": lambda: (frame(), M.sphere(1.5, 12), 4, 1),
    "L": lambda: (ell(), M.sphere(0.3, 12), 2, 1),
    "offset boxes": lambda: (box((0, 0, 0), (2, 2, 2)) + box((1, 1, 1), (3, 3, 3))
                             + box((2.5, 0, 0), (4, 1, 1.5)), M.sphere(0.25, 12), 5, 1),
    "slot": lambda: (box((0, 0, 0), (10, 10, 10)) - box((4, -1, 5), (6, 11, 11)),
                     M.sphere(0.5, 12), 3, 1),
    "rotated boxes": lambda: (ell().rotate((0, 0, 30))
                              + box((0, 0, 0), (2, 2, 2)).rotate((20, 35, 10)),
                              box((0, 0, 0), (1, 0.5, 0.3)), 6, 1),
    "both non-convex": lambda: (ell(), box((0, 0, 0), (1, 0.2, 0.2))
                                + box((0, 0, 0), (0.2, 1, 0.2)), 2, 2),
}


def assert_same_solid(ours, theirs, genus=True):
    """Same volume (1e-6), genus, a valid manifold, and nothing in one but not the other."""
    assert ours.status().name == "NoError" and not ours.is_empty()
    v = theirs.volume()
    assert ours.volume() == pytest.approx(v, rel=1e-6)
    assert not genus or ours.genus() == theirs.genus()
    assert (ours - theirs).volume() < 1e-6 * v and (theirs - ours).volume() < 1e-6 * v


@pytest.mark.parametrize("name", CASES)
def test_the_decomposed_sum_is_manifold3ds_sum(name):
    a, b, n_a, n_b = CASES[name]()
    assert not convex.is_convex(a)
    pieces = convex.convex_pieces(a)
    assert pieces is not None and len(pieces) == n_a
    assert len(convex.convex_pieces(b)) == n_b
    assert_same_solid(convex.minkowski_sum(a, b), a.minkowski_sum(b))


@pytest.mark.parametrize("name", ["frame", "offset boxes", "rotated boxes"])
def test_the_pieces_are_convex_and_tile_the_solid(name):
    a = CASES[name]()[0]
    pieces = convex.convex_pieces(a)
    assert all(convex.is_convex(q) and convex.equals_hull(q) for q in pieces)
    assert sum(q.volume() for q in pieces) == pytest.approx(a.volume(), rel=1e-9)
    # (pieces that only touch may stay apart in a union: no genus here)
    assert_same_solid(M.batch_boolean(pieces, m3d.OpType.Add), a, genus=False)


def test_a_missing_piece_is_caught():
    a, b = frame(), M.sphere(1.5, 12)
    pieces = convex.convex_pieces(a)
    short = convex.sum_of_pieces(pieces[1:], [b])
    with pytest.raises(AssertionError):
        assert_same_solid(short, a.minkowski_sum(b))


def test_a_wrong_hull_of_coplanar_sums_is_made_again():
    # boxes touching along faces and edges leave points inside the pieces' faces: the
    # vertex sums then hold coplanar clusters on which manifold3d's hull can come out
    # too small (elalish/manifold#1785); the same solid without those points is the truth
    touching = (box((0, 2, 3), (2, 3, 4)) - box((1, 1, 3), (2, 2, 4))
                + box((1, 2, 3), (3, 3, 6)) - box((0, 1, 1), (1, 2, 2)))
    clean = box((0, 2, 3), (3, 3, 4)) + box((1, 2, 4), (3, 3, 6))
    b = M.sphere(0.3, 8)
    assert_same_solid(convex.minkowski_sum(touching, b), clean.minkowski_sum(b))


def test_convexity_is_told_apart():
    assert convex.is_convex(M.sphere(1, 24)) and convex.is_convex(box((0, 0, 0), (1, 2, 3)))
    assert not convex.is_convex(ell()) and not convex.is_convex(frame())
    two = box((0, 0, 0), (1, 1, 1)) + box((2, 0, 0), (3, 1, 1))
    assert not convex.is_convex(two)
    assert [round(q.volume(), 9) for q in convex.convex_pieces(two)] == [1.0, 1.0]


def test_over_the_cap_falls_back_and_still_equals():
    tube = M.cylinder(4, 2, 2, 24) - M.cylinder(6, 1, 1, 24).translate((0, 0, -1))
    b = M.sphere(0.3, 8)
    assert convex.convex_pieces(tube) is None
    assert_same_solid(convex.minkowski_sum(tube, b), tube.minkowski_sum(b))
    assert convex.convex_pieces(frame(), cap=3) is None
    assert_same_solid(convex.minkowski_sum(frame(), b, cap=3), frame().minkowski_sum(b))


def test_a_closed_cavity_is_not_cut_away():
    """A box with a spherical void: its surface has two parts, the void's of negative
    volume; no union of convex pieces makes it, so the sum is manifold3d's (the void,
    shrunk, stays)."""
    holed = M.cube((4, 4, 4), True) - M.sphere(1.5, 16)
    b = M.sphere(0.3, 12)
    assert convex.convex_pieces(holed) is None
    assert_same_solid(convex.minkowski_sum(holed, b), holed.minkowski_sum(b))
    boxed = M.cube((4, 4, 4), True) - M.cube((1, 1, 1), True)    # a void of flat faces too
    assert convex.convex_pieces(boxed) is None


def test_a_curved_concave_surface_is_turned_away_before_its_planes_are_counted():
    """A cavity of 13,824 concave faces: over the cap's 8 planes a piece, told at once
    (counting the reflex edges in each of its planes would be a table of 13,824 squared)."""
    dish = M.cube((4, 4, 4), True) - M.sphere(1.5, 96).translate((0, 0, 2))
    assert convex.reflex_planes(dish, most=8 * convex.MAX_PIECES) is None
    assert convex.convex_pieces(dish) is None
    few = convex.reflex_planes(frame(), most=8 * convex.MAX_PIECES)
    assert few is not None and len(few[1]) == 8


def test_two_convex_members_sum_to_the_hull_holding_every_vertex_sum():
    # a box and a 64-segment sphere (a plate with rounded edges): manifold3d's own sum,
    # the hull of the vertex sums, turns a face inwards and leaves sums outside it
    a, b = M.cube((20, 20, 2), True), M.sphere(1.5, 64)
    va, vb = convex._vertices(a), convex._vertices(b)
    assert convex._outside(a.minkowski_sum(b), va, vb) > 1e-5
    ours = convex.minkowski_sum(a, b)
    assert convex._outside(ours, va, vb) <= convex.FLAT_REL and convex.is_convex(ours)
    assert ours.volume() > a.minkowski_sum(b).volume()
    # two boxes: a box, exactly
    two = convex.minkowski_sum(box((0, 0, 0), (2, 0.1, 2)), box((0, 0, 0), (1, 1, 1)))
    assert_same_solid(two, box((0, 0, 0), (3, 1.1, 3)))


def test_support_by_blocks_is_the_whole_maximum():
    """The vertex sums of a box and a 128-segment sphere (4,098 points) against the hull's
    9,000 faces: worked out a block of faces at a time, the same maximum as whole."""
    rng = np.random.default_rng(2)
    points, directions = rng.standard_normal((4098, 3)), rng.standard_normal((9000, 3))
    assert np.array_equal(convex.support(points, directions, block=1 << 14),
                          (points @ directions.T).max(axis=0))


FRAME_YAML = f"{ROOT}/bench/breadth/minkowski_frame.yaml"


def test_the_frame_scene_is_the_sum_and_compiles_to_the_same_bytes():
    q = Quality(segments=16, openscad_spheres=True)
    doc = gencompile.load(FRAME_YAML)
    (s,) = print_solids(gencompile.build(doc), q).solids
    from gencompile.mesh.primitives import sphere_mesh
    theirs = frame().minkowski_sum(sphere_mesh(1.5, 16, q))
    swap = [[1, 0, 0, 0], [0, 0, 1, 0], [0, 1, 0, 0]]        # the scene's matrix
    assert_same_solid(s.manifold, theirs.transform(swap))
    ours = convex.minkowski_sum(frame(), sphere_mesh(1.5, 16, q))      # the path it took
    assert s.manifold.num_tri() == ours.num_tri() != theirs.num_tri()
    one = gencompile.compile(gencompile.load(FRAME_YAML), "stl", options={"quality": q})
    two = gencompile.compile(gencompile.load(FRAME_YAML), "stl", options={"quality": q})
    assert one == two and len(one) > 1000


def test_three_members_sum_in_turn():
    doc = gencompile.load_string(
        "objects:\n  - minkowski:\n"
        "      - difference:\n"
        "          - box: {corner1: [0, 0, 0], corner2: [4, 4, 1]}\n"
        "          - box: {corner1: [1, 1, -1], corner2: [3, 3, 2]}\n"
        "      - box: {corner1: [0, 0, 0], corner2: [0.5, 0.5, 0.5]}\n"
        "      - box: {corner1: [0, 0, 0], corner2: [0.25, 0.25, 2]}\n", "m.yaml")
    (s,) = print_solids(gencompile.build(doc), Quality(segments=16)).solids
    # a square ring, outer 4 + 0.75 and hole 2 - 0.75 wide, 1 + 2.5 high
    assert s.manifold.volume() == pytest.approx((4.75 ** 2 - 1.25 ** 2) * 3.5, rel=1e-9)
    assert s.manifold.genus() == 1
