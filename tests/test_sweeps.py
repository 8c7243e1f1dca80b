"""2D profiles and sweeps: meshes by invariants (analytic volumes, OpenSCAD computing the
same), POV-Ray's splines, the SDL each sweep becomes, and the 2D/3D rules."""
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile import splines
from gencompile.mesh import Quality, print_solids

from conftest import ROOT, SHARED, requires

needs_openscad = requires(shutil.which("openscad") is None, "OpenSCAD is installed by `make test`")
needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")


def doc(text):
    return gencompile.load_string(text, "t.yaml")


def solids(text, segments=48):
    return [s.manifold for s in print_solids(gencompile.build(doc(text)),
                                             Quality(segments=segments)).solids]


def solid(text, segments=48):
    (m,) = solids(text, segments)
    assert m.status().name == "NoError"
    return m


def ngon_area(r, n):
    return n / 2 * r * r * math.sin(2 * math.pi / n)


def bounds(m):
    b = np.asarray(m.bounding_box())
    return b[:3], b[3:]


# ---------------------------------------------------------------- linear_extrude


def test_linear_extrude_of_a_profile_with_a_hole_is_exact():
    m = solid("objects:\n  - linear_extrude:\n      height: 4\n      profile:\n"
              "        difference:\n          - square: {size: [2, 3]}\n"
              "          - circle: {radius: 0.5}\n            translate: [1, 1.5, 0]\n", 48)
    assert m.volume() == pytest.approx((6 - ngon_area(0.5, 48)) * 4, rel=1e-9)
    assert m.genus() == 1
    lo, hi = bounds(m)
    assert lo.tolist() == pytest.approx([0, 0, 0]) and hi.tolist() == pytest.approx([2, 3, 4])


@pytest.mark.parametrize("top", [0, 0.5, 2])
def test_a_scaled_linear_extrude_is_a_frustum(top):
    m = solid(f"objects:\n  - linear_extrude: {{height: 3, scale: {top}, center: true,\n"
              "                     profile: {square: {size: [2, 4], center: true}}}\n")
    assert m.volume() == pytest.approx(8 * 3 * (1 + top + top * top) / 3, rel=1e-9)
    lo, hi = bounds(m)
    assert lo[2] == pytest.approx(-1.5) and hi[2] == pytest.approx(1.5)


def test_twist_turns_the_top_clockwise_seen_from_above():
    # OpenSCAD's sense: a positive twist takes the point (2, 0) of the bottom to (0, -2)
    m = solid("objects:\n  - linear_extrude: {height: 1, twist: 90, slices: 1,\n"
              "      profile: {polygon: {points: [[0, 0], [2, 0], [0, 1]]}}}\n")
    v = np.asarray(m.to_mesh().vert_properties)[:, :3]
    top = v[np.isclose(v[:, 2], 1)][:, :2]
    assert any(np.allclose(p, [0, -2]) for p in top)
    assert not any(np.allclose(p, [0, 2]) for p in top)


def test_twist_slices_follow_the_segments_as_openscad():
    # OpenSCAD 2021: slices = fragments(r) * twist / 360 when not given (here 64 * 90/360)
    m = solid("objects:\n  - linear_extrude: {height: 20, twist: 90,\n"
              "      profile: {square: {size: [20, 10], center: true}}}\n", 64)
    assert m.num_tri() == 4 * 2 * 16 + 4


# ---------------------------------------------------------------- rotate_extrude


def test_rotate_extrude_volume_is_the_polygonal_turn():
    # each horizontal section is an annulus of regular n-gons: exact for the polygon
    m = solid("objects:\n  - rotate_extrude:\n      profile: {square: {size: [1, 2]}, "
              "translate: [1, 0, 0]}\n", 40)
    assert m.volume() == pytest.approx(40 / 2 * math.sin(2 * math.pi / 40) * (4 - 1) * 2,
                                       rel=1e-9)
    assert m.genus() == 1


@pytest.mark.parametrize("angle", [90, -90])
def test_a_part_of_a_turn(angle):
    m = solid(f"objects:\n  - rotate_extrude:\n      angle: {angle}\n"
              "      profile: {square: {size: [1, 2]}, translate: [1, 0, 0]}\n", 40)
    n = 10                                   # 40 segments a turn: 10 for a quarter
    wedge = n / 2 * math.sin(math.pi / 2 / n) * (4 - 1) * 2
    assert m.volume() == pytest.approx(wedge, rel=1e-9)
    lo, hi = bounds(m)
    if angle > 0:                            # from +x counter-clockwise: the +y side
        assert lo[1] == pytest.approx(0, abs=1e-9) and hi[1] == pytest.approx(2)
    else:
        assert hi[1] == pytest.approx(0, abs=1e-9) and lo[1] == pytest.approx(-2)


def test_a_profile_on_the_negative_side_is_mirrored_as_openscad_does():
    pos = solid("objects:\n  - rotate_extrude: {angle: 90, profile: {circle: {radius: 1}, "
                "translate: [3, 0, 0]}}\n")
    neg = solid("objects:\n  - rotate_extrude: {angle: 90, profile: {circle: {radius: 1}, "
                "translate: [-3, 0, 0]}}\n")
    assert neg.volume() == pytest.approx(pos.volume(), rel=1e-9)
    lo, hi = bounds(neg)                     # the turn starts at -x, where the profile is
    assert hi[0] == pytest.approx(0, abs=1e-9) and hi[1] == pytest.approx(0, abs=1e-9)


def test_a_profile_across_the_axis_is_an_error_at_its_line(tmp_path):
    path = tmp_path / "cross.yaml"
    path.write_text("objects:\n  - box: {corner1: 0, corner2: 1}\n"
                    "  - rotate_extrude:\n      profile: {circle: {radius: 1}}\n")
    for target in ("stl", "pov"):
        out = tmp_path / f"o.{target}"
        r = subprocess.run([sys.executable, "-m", "gencompile.cli", str(path), "-t", target,
                            "-o", str(out)], capture_output=True, text=True)
        assert r.returncode == 2 and "3:5: error: the profile crosses the axis" in r.stderr
        assert not out.exists() and "Traceback" not in r.stderr


# ---------------------------------------------------------------- 2D shapes


def extruded_area(profile, segments=48):
    m = solid("objects:\n  - linear_extrude:\n      height: 1\n      profile:\n"
              + "".join("        " + ln + "\n" for ln in profile.splitlines()), segments)
    return m.volume()


def test_offsets():
    sq = "profile: {square: {size: 4}}"
    assert extruded_area("offset: {delta: 1, " + sq + "}") == pytest.approx(36)
    assert extruded_area("offset: {delta: -1, " + sq + "}") == pytest.approx(4)
    # a chamfer cuts each corner square to the offset distance from the corner
    chamfer = 36 - 4 * (math.sqrt(2) - 1) ** 2
    assert extruded_area("offset: {delta: 1, chamfer: true, " + sq + "}") == pytest.approx(chamfer)
    # round: the corners are quarter n-gons of radius 1
    assert extruded_area("offset: {r: 1, " + sq + "}", 256) == pytest.approx(16 + 16 + math.pi,
                                                                             rel=1e-3)


def test_polygon_paths_make_holes_and_2d_csg_and_repeats_combine():
    holed = ("polygon:\n  points: [[0, 0], [4, 0], [4, 4], [0, 4], [1, 1], [3, 1], [3, 3], [1, 3]]\n"
             "  paths: [[0, 1, 2, 3], [4, 5, 6, 7]]")
    assert extruded_area(holed) == pytest.approx(12)
    inter = ("intersection:\n  - square: {size: 2}\n  - square: {size: 2}\n"
             "    translate: [1, 1, 0]")
    assert extruded_area(inter) == pytest.approx(1)
    rep = ("union:\n  - repeat: {k: {from: 0, to: 3}}\n    square: {size: 1}\n"
           "    translate: [2*k, 0, 0]")
    assert extruded_area(rep) == pytest.approx(4)


def test_projection_and_slices_of_solids():
    shadow = "projection:\n  child: {sphere: {radius: 1}}"
    assert extruded_area(shadow, 64) == pytest.approx(math.pi, rel=2e-3)
    cut = ("projection:\n  cut: true\n  child: {box: {corner1: [-1, -2, -3], corner2: [1, 2, 1]}, "
           "rotate: [0, 0, 45]}")
    assert extruded_area(cut) == pytest.approx(8)
    sl = "slice:\n  height: 0.5\n  child: {cone: {base: [0, 0, 0], base_radius: 2, cap: [0, 0, 1], cap_radius: 0}}"
    assert extruded_area(sl, 64) == pytest.approx(ngon_area(1, 64), rel=1e-9)


def test_2d_definitions_are_shared_by_profiles():
    m = solids("define:\n  ring: {difference: [{circle: {radius: 2}}, {circle: {radius: 1}}]}\n"
               "objects:\n  - linear_extrude: {height: 1, profile: {ring: }}\n"
               "  - rotate_extrude: {profile: {ring: , translate: [5, 0, 0]}}\n", 32)
    assert m[0].volume() == pytest.approx(ngon_area(2, 32) - ngon_area(1, 32))
    sdl = gencompile.compile(doc("define:\n  ring: {circle: {radius: 1}}\n"
                                 "objects:\n  - linear_extrude: {height: 1, profile: {ring: }}\n"))
    assert "Def_ring" not in sdl and "prism {" in sdl


# ---------------------------------------------------------------- POV-Ray's splines


def test_spline_segments_pass_through_their_points():
    p = np.array([[0, 0], [1, 0], [2, 1], [1, 3], [0, 2], [-1, 1]], dtype=float)
    c = splines.sample(p, "cubic", 8)
    for q in p[1:-1]:                        # Catmull-Rom: through all but the two ends
        assert np.min(np.linalg.norm(c - q, axis=1)) < 1e-12
    b = splines.sample(p[:4], "bezier", 16)
    assert np.allclose(b[0], p[0]) and np.allclose(b[-1], p[3])
    assert np.allclose(b[8], 0.125 * p[0] + 0.375 * p[1] + 0.375 * p[2] + 0.125 * p[3])
    q = splines.sample(p[:3], "quadratic", 4)   # one segment from p1 to p2
    assert np.allclose(q[0], p[1]) and np.allclose(q[-1], p[2])


def test_prism_sub_shapes_follow_povray():
    pts = [[0, 0], [1, 0], [1, 1], [0, 0], [5, 5], [6, 5], [6, 6], [5, 5]]
    assert [len(s) for s in splines.prism_shapes(np.array(pts, float), "linear")] == [4, 4]
    with pytest.raises(ValueError, match="does not close"):
        splines.prism_shapes(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float), "cubic")


def test_prisms_linear_and_conic():
    frame = ("points: [[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1],\n"
             "         [-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5]]")
    m = solid("objects:\n  - prism:\n      height1: 0.5\n      height2: 2\n      " + frame + "\n")
    assert m.volume() == pytest.approx(3 * 1.5) and m.genus() == 1
    lo, hi = bounds(m)
    assert (lo[1], hi[1]) == pytest.approx((0.5, 2)) and hi[2] == pytest.approx(1)
    cone = solid("objects:\n  - prism: {sweep: conic, height1: 0, height2: 1,\n"
                 "      points: [[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]]}\n")
    assert cone.volume() == pytest.approx(4 / 3)
    cut = solid("objects:\n  - prism: {sweep: conic, height1: 0.5, height2: 1,\n"
                "      points: [[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]]}\n")
    assert cut.volume() == pytest.approx(4 / 3 * (1 - 0.125))


def test_lathe_and_sor_turn_about_y():
    lathe = solid("objects:\n  - lathe: {points: [[1, 0], [2, 0], [2, 2], [1, 2], [1, 0]]}\n", 40)
    assert lathe.volume() == pytest.approx(ngon_area(2, 40) * 2 - ngon_area(1, 40) * 2)
    lo, hi = bounds(lathe)
    assert (lo[1], hi[1]) == pytest.approx((0, 2))
    # radius squared constant: a cylinder between the second and the next-to-last point
    sor = solid("objects:\n  - sor: {points: [[1, -1], [1, 0], [1, 1], [1, 3], [1, 4]]}\n", 40)
    assert sor.volume() == pytest.approx(ngon_area(1, 40) * 3)
    lo, hi = bounds(sor)
    assert (lo[1], hi[1]) == pytest.approx((0, 3))


def test_spline_meshes_converge_as_segments_grow():
    text = ("objects:\n  - lathe: {spline: bezier, points: [[0, 0], [2, 0], [2, 1], [1, 2],\n"
            "                                         [1, 2], [0.5, 2.5], [0.2, 3], [0, 3]]}\n")
    coarse, fine, finest = (solid(text, n).volume() for n in (32, 128, 512))
    assert abs(fine - finest) < abs(coarse - finest) / 8


# ---------------------------------------------------------------- SDL


def test_sdl_keeps_native_objects_and_lowers_the_rest():
    sdl = gencompile.compile(doc(
        "objects:\n"
        "  - linear_extrude: {height: 2, center: true, profile: {square: {size: 1}}}\n"
        "  - linear_extrude: {height: 2, twist: 30, profile: {square: {size: 1}}}\n"
        "  - rotate_extrude: {profile: {circle: {radius: 1}, translate: [3, 0, 0]}}\n"
        "  - rotate_extrude: {angle: 90, profile: {circle: {radius: 1}, translate: [3, 0, 0]}}\n"
        "  - prism: {height1: 0, height2: 1, spline: quadratic,\n"
        "            points: [[0, 1], [0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]}\n"
        "  - lathe: {spline: bezier, points: [[0, 0], [1, 0], [1, 1], [0, 1]]}\n"
        "  - sor: {points: [[0, -1], [1, 0], [1, 1], [0, 2]], open: true}\n"))
    assert "linear_sweep linear_spline -1, 1, 5," in sdl
    assert sdl.count("mesh2 {") == 2 and "// linear_extrude, as a mesh" in sdl \
        and "// rotate_extrude, as a mesh" in sdl
    assert sdl.count("lathe {") == 2 and "linear_sweep quadratic_spline 0, 1, 6," in sdl
    assert "bezier_spline 4," in sdl and "sor {" in sdl and "open" in sdl


def test_a_generator_of_prisms_is_one_formatting_pass():
    sdl = gencompile.compile(doc(
        "objects:\n  - repeat: {k: {from: 1, to: 3}}\n"
        "    prism: {height1: 0, height2: k, points: [[0, 0], [k, 0], [0, k], [0, 0]]}\n"))
    assert sdl.count("prism {") == 3 and "linear_sweep linear_spline 0, 3, 4," in sdl
    assert "<3, 0>, <0, 3>" in sdl


@needs_povray
def test_native_sweeps_render_like_their_meshes(tmp_path):
    text = open(os.path.join(ROOT, "examples", "sweeps.yaml"), encoding="utf-8").read()
    q = Quality(segments=128)
    native, meshed = tmp_path / "native.pov", tmp_path / "meshed.pov"
    native.write_text(gencompile.compile(doc(text), options={"quality": q}))
    meshed.write_text(gencompile.compile(doc(text), options={
        "quality": q, "lower_to_mesh": ["linear_extrude", "rotate_extrude", "prism", "lathe",
                                        "sor"]}))
    assert "prism {" in native.read_text() and "prism {" not in meshed.read_text()
    r = subprocess.run([sys.executable, os.path.join(SHARED, "tools", "compare-render"),
                        str(native), str(meshed)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr


# ---------------------------------------------------------------- OpenSCAD


SWEEPS_YAML = os.path.join(ROOT, "tests", "scad", "sweeps.yaml")


@needs_openscad
def test_sweeps_match_openscad(tmp_path):
    ref = tmp_path / "ref.stl"
    subprocess.run(["openscad", "-D", "$fn=48", "-o", str(ref),
                    os.path.join(ROOT, "tests", "scad", "sweeps.scad")],
                   check=True, capture_output=True, timeout=600)
    theirs = trimesh.load(str(ref))
    ours = solid(open(SWEEPS_YAML, encoding="utf-8").read(), 48)
    # the twisted profile's hole is split along the other diagonal by OpenSCAD: 0.12%
    assert ours.volume() == pytest.approx(theirs.volume, rel=2e-3)
    lo, hi = bounds(ours)
    zup = np.array([[1, 0, 0], [0, 0, 1], [0, 1, 0]])
    assert np.allclose(np.sort(np.stack([lo, hi]) @ zup.T, axis=0), theirs.bounds, atol=1e-3)


def test_a_generator_first_in_a_2d_difference_or_intersection_stands_for_its_members():
    # as in 3D CSG: the first instance minus the others, what all instances share
    diff = ("difference:\n  - repeat: {k: {from: 0, to: 1}}\n    square: {size: 2}\n"
            "    translate: [k, 0, 0]")
    assert extruded_area(diff) == pytest.approx(2)
    inter = ("intersection:\n  - repeat: {k: {from: 0, to: 1}}\n    square: {size: 2}\n"
             "    translate: [k, 0, 0]")
    assert extruded_area(inter) == pytest.approx(2)


def test_literal_runs_of_prisms_and_of_2d_shapes():
    # runs of written-out siblings (gencompile.expand.runs) give the bytes one by one does
    from gencompile import backends
    from gencompile.expand import expand
    from gencompile.result import Result
    from gencompile.schema import validate
    prisms = "".join(f"  - prism: {{height1: 0, height2: {1 + i / 10}, points: [[0, 0], "
                     f"[{i + 1}, 0], [0, 1], [0, 0]]}}\n" for i in range(20))
    circles = "".join(f"          - circle: {{radius: 0.2}}\n            translate: [{i}, 0, 0]\n"
                      for i in range(20))
    text = ("objects:\n" + prisms + "  - linear_extrude:\n      height: 1\n      profile:\n"
            "        union:\n" + circles)
    d = doc(text)
    validate(d)
    fast, slow = expand(d), expand(d, vectorise=False)
    assert isinstance(fast.objects[0], gencompile.ir.InstanceSet) and len(fast.objects) == 2
    assert backends.emit("pov", fast, {}, Result()) == backends.emit("pov", slow, {}, Result())
    # mesh targets get the run's members back: the same solids as one by one
    q = {"quality": Quality(segments=16)}
    assert backends.emit("stl", fast, q, Result()) == backends.emit("stl", slow, q, Result())
    vs = sum(s.manifold.volume() for s in print_solids(slow, Quality(segments=16)).solids)
    assert vs == pytest.approx(sum((i + 1) / 2 * (1 + i / 10) for i in range(20))
                               + 20 * ngon_area(0.2, 16), rel=1e-9)
