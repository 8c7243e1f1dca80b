"""The quadric kind: SDL as POV-Ray has it; meshes as level sets inside a finite bound
(a finite member of an intersection or difference, clipped_by, or its own terms),
checked by volume and genus against analytic solids; errors where it is unbounded."""
import io
import math

import pytest
import trimesh

import gencompile
from gencompile.diagnostics import BackendError, ExpandError

CYLINDERS = ("define:\n"
             "  Cylinder_X: {quadric: {squares: [0, 1, 1], constant: -1}}\n"
             "  Cylinder_Y: {quadric: {squares: [1, 0, 1], constant: -1}}\n")


def compiled(text, target="pov"):
    return gencompile.compile(gencompile.load_string(text, "q.yaml"), target)


def mesh_of(text) -> trimesh.Trimesh:
    out = compiled(text, "stl")
    data = next(iter(out.values())) if isinstance(out, dict) else out
    return trimesh.load(io.BytesIO(data if isinstance(data, bytes) else data.encode()),
                        file_type="stl")


def genus(m: trimesh.Trimesh) -> int:
    return (2 - m.euler_number) // 2


def test_quadric_is_written_as_povray_has_it():
    sdl = compiled("objects:\n  - quadric: {squares: [1, 0, 1], products: [0, 2, 0], "
                   "linear: [0, -1, 0], constant: -0.5}\n")
    assert "quadric { <1, 0, 1>, <0, 2, 0>, <0, -1, 0>, -0.5 }" in sdl


def test_crossed_infinite_cylinders_are_a_steinmetz_solid():
    # x² + z² < 1 and y² + z² < 1, bounded only by each other: 16/3 r³
    m = mesh_of(CYLINDERS + "objects:\n  - intersection: [{Cylinder_X: }, {Cylinder_Y: }]\n"
                "    scale: 2\n")
    assert m.is_watertight and genus(m) == 0
    assert m.volume == pytest.approx(16 / 3 * 8, rel=0.01)


def test_quadric_holes_cut_from_a_finite_solid():
    # intee1.pov's solid: two tunnels of radius 0.5 crossing it, against the same cut by
    # finite cylinders
    holes = ("      - Cylinder_X:\n        scale: [1, 0.5, 0.5]\n"
             "      - Cylinder_Y:\n        scale: [0.5, 1, 0.5]\n")
    exact = ("      - cylinder: {base: -2*x, cap: 2*x, radius: 0.5}\n"
             "      - cylinder: {base: -2*y, cap: 2*y, radius: 0.5}\n")
    head = CYLINDERS + "objects:\n  - difference:\n      - intersection: [{Cylinder_X: }, {Cylinder_Y: }]\n"
    ours, theirs = mesh_of(head + holes), mesh_of(head + exact)
    assert ours.is_watertight and genus(ours) == 3 == genus(theirs)
    assert ours.volume == pytest.approx(theirs.volume, rel=0.01)


def test_bounded_quadric_alone_and_a_clipped_paraboloid():
    ellipsoid = mesh_of("objects:\n  - quadric: {squares: [1, 4, 0.25], constant: -1}\n")
    assert ellipsoid.volume == pytest.approx(4 / 3 * math.pi * 1 * 0.5 * 2, rel=0.01)
    paraboloid = mesh_of("objects:\n  - quadric: {squares: [1, 0, 1], linear: [0, -1, 0]}\n"
                         "    clipped_by: {box: {corner1: [-2, -1, -2], corner2: [2, 1, 2]}}\n")
    assert paraboloid.volume == pytest.approx(math.pi / 2, rel=0.01)   # x² + z² < y < 1


@pytest.mark.parametrize("objects, message", [
    ("  - quadric: {squares: [1, 1, 0], constant: -1}\n", "this quadric is unbounded"),
    ("  - intersection:\n      - quadric: {squares: [1, 1, -1]}\n"
     "      - plane: {normal: y, distance: 1}\n", "this intersection of quadrics is unbounded"),
])
def test_unbounded_quadric_on_a_mesh_target_is_an_error(objects, message):
    with pytest.raises(BackendError) as e:
        compiled("objects:\n" + objects, "stl")
    assert message in str(e.value) and e.value.span.line == 2


def test_quadric_without_terms_is_refused():
    with pytest.raises(ExpandError) as e:
        compiled("objects:\n  - quadric: {squares: [0, 0, 0], constant: 1}\n")
    assert "a quadric needs a second- or first-degree term" in str(e.value)
