"""Mesh targets: manifold3d evaluation checked by invariants, and every exporter."""
import io
import json
import math
import os
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile.mesh import Quality, print_solids

from conftest import ROOT, requires


def scene(text):
    return gencompile.build(gencompile.load_string(text, "t.yaml"))


def solid_volume(text, **q):
    (s,) = print_solids(scene(text), Quality(**q)).solids
    assert s.manifold.status().name == "NoError"
    return s.manifold


def polygon_area(r, n):
    return n / 2 * r * r * math.sin(2 * math.pi / n)


# ---------------------------------------------------------------- invariants


def test_box_and_csg_volumes_are_exact():
    m = solid_volume("objects:\n  - box: {corner1: [0, 0, 0], corner2: [2, 3, 4]}\n")
    assert m.volume() == pytest.approx(24, abs=1e-9) and m.genus() == 0
    m = solid_volume("objects:\n  - difference:\n      - box: {corner1: 0, corner2: 4}\n"
                     "      - box: {corner1: 1, corner2: [3, 3, 5]}\n")
    assert m.volume() == pytest.approx(64 - 2 * 2 * 3, abs=1e-9)
    assert m.genus() == 0   # a cup, not a ring
    m = solid_volume("objects:\n  - difference:\n      - box: {corner1: 0, corner2: 4}\n"
                     "      - box: {corner1: [1, 1, -1], corner2: [3, 3, 5]}\n")
    assert m.genus() == 1   # a hole through it


@pytest.mark.parametrize("segments", [16, 64])
def test_cylinder_and_cone_volumes_match_their_polygons(segments):
    m = solid_volume("objects:\n  - cylinder: {base: [0, 0, 0], cap: [0, 2, 0], radius: 1.5}\n",
                     segments=segments)
    assert m.volume() == pytest.approx(polygon_area(1.5, segments) * 2, rel=1e-9)
    m = solid_volume("objects:\n  - cone: {base: [1, 1, 1], base_radius: 1, cap: [4, 5, 1], "
                     "cap_radius: 0}\n", segments=segments)
    assert m.volume() == pytest.approx(polygon_area(1, segments) * 5 / 3, rel=1e-9)


def test_sphere_and_torus_volumes_within_the_tessellation_tolerance():
    for seg, tol in ((32, 0.03), (128, 0.002)):
        m = solid_volume("objects:\n  - sphere: {center: [1, 2, 3], radius: 2}\n", segments=seg)
        assert m.volume() == pytest.approx(4 / 3 * math.pi * 8, rel=tol)
        assert m.surface_area() == pytest.approx(4 * math.pi * 4, rel=tol)
    m = solid_volume("objects:\n  - torus: {major: 3, minor: 1}\n", segments=128)
    assert m.volume() == pytest.approx(2 * math.pi ** 2 * 3, rel=0.002)
    bb = m.bounding_box()    # in the x-z plane, as POV-Ray's torus
    assert bb[1] == pytest.approx(-1, abs=1e-6) and bb[4] == pytest.approx(1, abs=1e-6)


def test_plane_half_spaces_trim_like_povray():
    # POV-Ray's plane {x - y, -sqrt(2)/2} is the half-space below y = x + 1.
    leaf = solid_volume(open(os.path.join(ROOT, "examples/thesis/fig18.yaml")).read()
                        .split("objects:")[0] + "objects:\n  - pyramid:\n")
    assert leaf.volume() == pytest.approx(4 / 3, abs=1e-9)
    m = solid_volume("objects:\n  - intersection:\n      - box: {corner1: -1, corner2: 1}\n"
                     "      - plane: {normal: [0, 2, 0], distance: 0.5}\n")
    assert m.volume() == pytest.approx(4 * 1.5, abs=1e-9)


def test_transforms_and_instance_sets():
    m = solid_volume("objects:\n  - box: {corner1: 0, corner2: 1}\n    scale: [2, 3, 4]\n"
                     "    rotate: [30, 45, 60]\n    translate: [5, 5, 5]\n")
    assert m.volume() == pytest.approx(24, abs=1e-9)
    m = solid_volume("objects:\n  - repeat: {i: {from: 0, to: 9}}\n"
                     "    box: {corner1: [2*i, 0, 0], corner2: [2*i + 1, 1, 1]}\n")
    assert m.volume() == pytest.approx(10) and len(m.decompose()) == 10
    # overlapping instances are unioned, not summed
    m = solid_volume("objects:\n  - repeat: {i: [0, 0.5]}\n"
                     "    box: {corner1: [i, 0, 0], corner2: [i + 1, 1, 1]}\n")
    assert m.volume() == pytest.approx(1.5)


def _openscad_volume(scad, tmp_path, **defines):
    out = tmp_path / "o.stl"
    args = ["openscad", "-o", str(out), scad]
    for k, v in defines.items():
        args[1:1] = ["-D", f"{k}={v}"]
    subprocess.run(args, check=True, capture_output=True, timeout=600)
    return trimesh.load(str(out)).volume


needs_openscad = requires(shutil.which("openscad") is None,
                          "OpenSCAD is installed by `make test`")


@needs_openscad
def test_fig04_part_matches_an_independent_openscad_computation(tmp_path):
    ours = print_solids(gencompile.build(os.path.join(ROOT, "examples/thesis/fig04.yaml")),
                        only=["egb_part"]).solids[0].manifold
    ref = _openscad_volume(os.path.join(ROOT, "tests/scad/fig04.scad"), tmp_path)
    assert ours.volume() == pytest.approx(ref, rel=1e-4)
    assert ours.genus() == 4 and len(ours.decompose()) == 1


@needs_openscad
@pytest.mark.parametrize("depth", [1, 2, 3])
def test_sierpinski_matches_openscad(tmp_path, depth):
    ours = print_solids(gencompile.build(os.path.join(ROOT, "examples/thesis/fig18.yaml"),
                                         params={"depth": str(depth)}),
                        only=["pyramid"]).solids[0].manifold
    ref = _openscad_volume(os.path.join(ROOT, "tests/scad/sierpinski.scad"), tmp_path,
                           depth=depth)
    assert ours.volume() == pytest.approx(ref, rel=1e-9)


def test_progress_counts_the_selected_objects():
    seen = []
    print_solids(gencompile.build(os.path.join(ROOT, "examples/thesis/fig04.yaml")),
                 only=["egb_part"], progress=lambda i, n, label: seen.append((i, n, label)))
    assert seen[-1] == (1, 1, "objects")      # not (4, 1): the part is the 4th object


# Found by the random scenes: half-spaces that leave nothing, or a flat sliver.
_EMPTY_CUTS = {
    "disjoint_instances_cut": """
  - intersection:
      - repeat: {t: {from: 0, to: 1, count: 2}}
        sphere: {center: "[t*2, sin(t*pi), 0]", radius: 1.0}
      - plane: {normal: y, distance: 0}
""",
    "box_cut_at_its_face": """
  - intersection:
      - box: {corner1: [0, 0, 0], corner2: [1, 0.5, 1]}
      - plane: {normal: y, distance: 0}
""",
    "instances_of_an_empty_template": """
  - sphere: {radius: 1}
  - repeat: {i: [0, 1, 2]}
    union:
      - difference:
          - sphere: {center: [0, -1, 0], radius: 1}
          - plane: {normal: y, distance: 0}
    translate: "[i, 0, 0]"
""",
}


@pytest.mark.parametrize("case", sorted(_EMPTY_CUTS))
def test_cuts_that_leave_nothing_give_no_mesh_and_no_internal_error(case):
    import gencompile
    from gencompile.diagnostics import BackendError
    text = ("camera: {location: [0, 2, -8], look_at: [0, 0, 0]}\n"
            "lights: [{location: [10, 10, -10]}]\nobjects:" + _EMPTY_CUTS[case])
    doc = gencompile.load_string(text, "cut.yaml")
    glb = gencompile.compile(doc, "glb", options={})
    assert glb[:4] == b"glTF"
    if case == "instances_of_an_empty_template":   # only the plain sphere is left
        stl = trimesh.load(trimesh.util.wrap_as_stream(gencompile.compile(doc, "stl", options={})),
                           file_type="stl")
        assert stl.is_watertight and abs(stl.volume - 4 / 3 * np.pi) < 0.1
    else:
        with pytest.raises(BackendError, match="no finite solid"):
            gencompile.compile(doc, "stl", options={})
