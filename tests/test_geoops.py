"""hull, minkowski, clipped_by / bounded_by, isosurface and blob: SDL, meshes by
invariants (volumes against analytic values), the function translator against POV-Ray's
own evaluation, and errors at the user's line."""
import math
import re
import shutil
import subprocess

import numpy as np
import pytest

import gencompile
from gencompile import ir
from gencompile.diagnostics import GenCompileError
from gencompile.mesh import Quality, display_parts, print_solids

from conftest import requires

HEAD = "camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\nobjects:\n"
needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")


def doc(body, params=""):
    return gencompile.load_string(params + HEAD + body, "g.yaml")


def volumes(body, segments=64, params=""):
    ev = print_solids(gencompile.build(doc(body, params)), Quality(segments=segments))
    return [s.manifold.volume() for s in ev.solids], ev


def rounded_box(inner, r):
    """Volume of a box of side `inner` grown by r in every direction (Minkowski with a ball)."""
    return inner ** 3 + 6 * inner ** 2 * r + 3 * math.pi * r ** 2 * inner + 4 / 3 * math.pi * r ** 3


# ------------------------------------------------------------------ hull, minkowski

def test_hull_of_eight_spheres_is_the_rounded_cube():
    (v,), _ = volumes("  - hull:\n"
                      "      - repeat: {i: {from: 0, to: 1}, j: {from: 0, to: 1}, k: {from: 0, to: 1}}\n"
                      "        sphere: {center: [2*i, 2*j, 2*k], radius: 0.5}\n", segments=96)
    assert v == pytest.approx(rounded_box(2, 0.5), rel=4e-3)


def test_minkowski_of_a_box_and_a_sphere_rounds_its_edges():
    (v,), _ = volumes("  - minkowski:\n"
                      "      - box: {corner1: -1, corner2: 1}\n"
                      "      - sphere: {radius: 0.25}\n", segments=96)
    assert v == pytest.approx(rounded_box(2, 0.25), rel=2e-3)


def test_hull_and_minkowski_work_inside_csg_and_templates():
    body = ("  - difference:\n"
            "      - hull:\n"
            "          - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}\n"
            "          - box: {corner1: [3, 0, 0], corner2: [4, 1, 1]}\n"
            "      - box: {corner1: [1, -1, -1], corner2: [3, 2, 2]}\n")
    (v,), _ = volumes(body)
    assert v == pytest.approx(2.0)
    define = ("define:\n  rounded:\n    params: [s]\n    minkowski:\n"
              "      - box: {corner1: 0, corner2: s}\n      - sphere: {radius: 0.1}\n")
    (v,), _ = volumes("  - rounded: {s: 1}\n    scale: 2\n", segments=96, params=define)
    assert v == pytest.approx(8 * rounded_box(1, 0.1), rel=2e-3)


def test_hull_in_sdl_is_a_mesh2_of_the_hull():
    sdl = gencompile.compile(doc("  - hull:\n      - sphere: {radius: 1}\n"
                                 "      - sphere: {center: [3, 0, 0], radius: 1}\n"
                                 "    translate: [0, 1, 0]\n"))
    assert "mesh2 {\n  // hull, as a mesh" in sdl and "translate <0, 1, 0>" in sdl
    block = sdl[sdl.index("vertex_vectors"):sdl.index("face_indices")]
    xs = [float(m.group(1)) for m in re.finditer(r"<([-0-9.e]+), [-0-9.e]+, [-0-9.e]+>", block)]
    assert min(xs) == pytest.approx(-1, abs=1e-6) and max(xs) == pytest.approx(4, abs=1e-6)


def test_a_hull_of_a_plane_is_an_error_at_its_line():
    with pytest.raises(GenCompileError, match="a hull's members must be finite") as e:
        gencompile.compile(doc("  - hull:\n      - plane: {normal: y}\n"
                               "      - sphere: {radius: 1}\n"), "stl")
    assert e.value.span.line == 3


# ------------------------------------------------------------------ clipped_by, bounded_by

def test_clipped_by_a_plane_keeps_the_inside_of_it():
    (v,), _ = volumes("  - sphere: {radius: 1}\n    clipped_by: {plane: {normal: [0, -1, 0]}}\n",
                      segments=128)
    assert v == pytest.approx(2 / 3 * math.pi, rel=2e-3)


def test_clips_are_in_the_objects_own_frame_before_its_transforms():
    body = ("  - sphere: {radius: 1}\n"
            "    clipped_by: [{plane: {normal: [0, -1, 0]}}, {box: {corner1: [0, -2, -2], corner2: 2}}]\n"
            "    translate: [0, 5, 0]\n")
    (v,), ev = volumes(body, segments=128)
    assert v == pytest.approx(1 / 3 * math.pi, rel=3e-3)       # a quarter sphere
    box = np.asarray(ev.solids[0].manifold.bounding_box())
    assert box[1] == pytest.approx(5) and box[0] == pytest.approx(0)
    sdl = gencompile.compile(doc(body))
    assert re.search(r"clipped_by \{ plane \{ <0, -1, 0>, 0 \} box \{ <0, -2, -2>, <2, 2, 2> \} \}"
                     r"\s+translate <0, 5, 0>", sdl)


def test_a_clip_on_a_transformed_template_wraps_it_in_a_union():
    define = ("define:\n  ball:\n    params: [h]\n    sphere: {radius: 1}\n"
              "    translate: [0, h, 0]\n")
    scene = gencompile.build(doc("  - ball: {h: 1}\n    clipped_by: {plane: {normal: y, distance: 1}}\n",
                                 define))
    (u,) = scene.objects
    assert isinstance(u, ir.CSG) and u.clipped_by and not u.children[0].clipped_by
    (v,), _ = volumes("  - ball: {h: 1}\n    clipped_by: {plane: {normal: y, distance: 1}}\n",
                      128, define)
    assert v == pytest.approx(2 / 3 * math.pi, rel=2e-3)   # cut at y = 1, its centre: half


def test_bounded_by_is_written_and_clips_meshes():
    body = "  - sphere: {radius: 1}\n    bounded_by: {box: {corner1: -1.01, corner2: 1.01}}\n"
    assert "bounded_by { box { <-1.01, -1.01, -1.01>, <1.01, 1.01, 1.01> } }" in \
        gencompile.compile(doc(body))
    (v,), _ = volumes(body)
    (w,), _ = volumes("  - sphere: {radius: 1}\n")
    assert v == pytest.approx(w, rel=1e-9)


def test_a_clipped_union_is_one_part_for_viewers():
    body = ("  - union:\n      - sphere: {radius: 1}\n      - sphere: {center: [1.5, 0, 0], radius: 1}\n"
            "    clipped_by: {plane: {normal: [0, 1, 0]}}\n")
    parts = display_parts(gencompile.build(doc(body)), Quality(segments=32)).parts
    assert len(parts) == 1 and parts[0].vertices[:, 1].max() <= 1e-9


def test_clipped_by_inside_a_generator():
    body = ("  - repeat: {i: {from: 0, to: 2}}\n    sphere: {radius: 1}\n"
            "    clipped_by: {plane: {normal: [0, -1, 0], distance: -0.4*i}}\n"
            "    translate: [3*i, 0, 0]\n")
    vs, _ = volumes(body, segments=128)
    cap = [math.pi * (1 - h) ** 2 * (2 + h) / 3 for h in (0, 0.4, 0.8)]   # y >= h
    assert sorted(vs, reverse=True) == pytest.approx(cap, rel=5e-3)


# ------------------------------------------------------------------ isosurface

TORUS = ("  - isosurface:\n"
         "      function: (sqrt(x*x + z*z) - R)^2 + y*y - r*r\n"
         "      contained_by: {box: {corner1: [-1.3, -0.3, -1.3], corner2: [1.3, 0.3, 1.3]}}\n")
TORUS_PARAMS = "params: {R: 1, r: 0.25}\n"


def test_isosurface_torus_volume_converges_to_the_exact_value():
    exact = 2 * math.pi ** 2 * 1 * 0.25 ** 2
    errors = [abs(volumes(TORUS, n, TORUS_PARAMS)[0][0] / exact - 1) for n in (16, 32, 64)]
    assert errors == sorted(errors, reverse=True) and errors[-1] < 0.007, errors
    assert errors[-1] < errors[-2] / 3                 # about second order in the grid


def test_the_grid_is_the_one_manifold3d_samples():
    import manifold3d as m3d
    from gencompile.mesh.implicit import grid
    lo, hi, edge = np.array([0.1, -2, 3]), np.array([0.77, -1.1, 3.9]), 0.13
    asked = []
    m3d.Manifold.level_set(lambda x, y, z: asked.append((x, y, z)) or 0.3 - abs(x - 0.4),
                           [*lo, *hi], edge)
    n, half = grid(lo, hi, edge)
    j = (np.array(asked) - lo) / half
    assert np.abs(j - np.round(j)).max() < 1e-6
    j = np.round(j).astype(int)
    assert j.min() >= -1 and np.all(j.max(axis=0) <= 2 * n + 1)
    assert np.all(j % 2 == j[:, :1] % 2)        # all even or all odd


def test_isosurface_contained_by_a_sphere_is_cut_by_it():
    # f = y: inside below y = 0.5, within the unit sphere: the sphere minus a cap
    (v,), _ = volumes("  - isosurface:\n      function: y\n      threshold: 0.5\n"
                      "      contained_by: {sphere: {radius: 1}}\n", segments=48)
    h = 0.5
    assert v == pytest.approx(4 / 3 * math.pi - math.pi * h ** 2 * (3 - h) / 3, rel=1e-2)


def test_isosurface_sdl_has_the_translated_function():
    sdl = gencompile.compile(doc(TORUS + "      threshold: 0.01\n      open: true\n",
                                 TORUS_PARAMS))
    assert ("function { ((pow((sqrt(((x * x) + (z * z))) - 1), 2) + (y * y)) - (0.25 * 0.25)) }"
            in sdl)
    assert "contained_by { box { <-1.3, -0.3, -1.3>, <1.3, 0.3, 1.3> } }" in sdl
    assert "threshold 0.01" in sdl and "\n  open\n" in sdl


# every builtin a function of x, y, z may call, and every operator
FUNCTIONS = [
    "sin(x) + cos(y) + tan(z*0.5)", "asin(x*0.9) + acos(y*0.9) + atan(z)", "sqrt(x*x + 1)",
    "exp(x) + log(abs(y) + 1) + ln(abs(z) + 2) + log10(abs(x) + 3)",
    "abs(x) + floor(3*y) + ceil(3*z) + int(-2.5*x)", "radians(90*x) + degrees(y)",
    "sinh(x) + cosh(y) + tanh(z)", "atan2(y, x + 2) + pow(abs(x) + 1, 1.5) + mod(5*x, 0.7)",
    "min(x, y, z) + max(x, y) + clamp(3*x, -1, 0.5)", "sign(x) + if(y > 0, 2, -3)",
    "x^2 - y % 0.3 + -z", "(x < y) + (x <= y) + (x > z) + (x >= z) + (x == x) + (y != z)",
    "(x > 0 && y > 0) + 2*(x > 0 || z > 0) + 4*(!(y > 0))", "pi*x + tau*y + e*z + k",
]


@needs_povray
def test_translated_functions_are_what_povray_evaluates(tmp_path):
    from gencompile.scalar_function import checked
    from gencompile.values import num
    pts = np.random.default_rng(2011).uniform(-1, 1, (6, 3))
    pts[0] = (0.25, -0.5, 0.75)
    lines = []
    ours = []
    for i, text in enumerate(FUNCTIONS):
        fn = checked(text, None, {"pi": num(math.pi), "tau": num(2 * math.pi),
                                  "e": num(math.e), "k": num(-0.75)})
        lines.append(f"#declare F{i} = function(x, y, z) {{ {fn.sdl()} }};")
        for p in pts.tolist():
            lines.append(f'#debug concat("V {i} ", str(F{i}({p[0]!r}, {p[1]!r}, {p[2]!r}), 0, 12), "\\n")')
        ours.append(fn.values(pts))
    (tmp_path / "f.pov").write_text("#version 3.7;\n" + "\n".join(lines) +
                                    "\ncamera { location -5*z look_at 0 }\n")
    r = subprocess.run(["povray", "+If.pov", "-D", "+W2", "+H2", "+WT1", "+Of.png"],
                       cwd=tmp_path, capture_output=True, text=True, timeout=60)
    got = {}
    for m in re.finditer(r"^V (\d+) (\S+)$", r.stderr + r.stdout, re.M):
        got.setdefault(int(m.group(1)), []).append(float(m.group(2)))
    for i, text in enumerate(FUNCTIONS):
        assert got.get(i) == pytest.approx(ours[i], abs=1e-9), text


@pytest.mark.parametrize("function, message, column", [
    ("x + q", "unknown name 'q'", 24),
    ("x + [1, 2, 3]", "numbers only, not vectors", 24),
    ("rand(x)", "rand() has no POV-Ray function spelling", 20),
    ("round(x)", "round() has no POV-Ray function spelling", 20),
    ("vlength(x)", "vlength() cannot be used in a function of x, y, z", 20),
    ("sin(x, y)", "sin() takes 1 argument", 20),
    ("x +", "the expression ends too early", 20),
])
def test_bad_functions_are_errors_at_their_column(function, message, column):
    with pytest.raises(GenCompileError, match=re.escape(message)) as e:
        gencompile.compile(doc(f"  - isosurface: {{function: '{function}'}}\n"))
    assert e.value.span.line == 3 and e.value.span.column >= column


def test_a_per_instance_name_in_a_function_is_an_error():
    with pytest.raises(GenCompileError, match="'i' must be one number"):
        gencompile.compile(doc("  - repeat: {i: {from: 1, to: 3}}\n"
                               "    isosurface: {function: x*x + y*y + z*z - i}\n"))


def test_isosurface_container_must_be_a_plain_box_or_sphere():
    with pytest.raises(GenCompileError, match="contained by a box or a sphere") as e:
        gencompile.compile(doc("  - isosurface:\n      function: x\n"
                               "      contained_by: {cylinder: {base: 0, cap: 1, radius: 1}}\n"))
    assert e.value.span.line == 5


# ------------------------------------------------------------------ blob

def test_blob_sphere_component_is_povrays_field():
    # strength s, radius R, threshold t: the surface where s(1 - (r/R)^2)^2 = t
    s, R, t = 2.0, 1.5, 0.5
    rho = R * math.sqrt(1 - math.sqrt(t / s))
    (v,), _ = volumes(f"  - blob:\n      threshold: {t}\n"
                      f"      components: [{{sphere: {{radius: {R}, strength: {s}}}}}]\n", 48)
    assert v == pytest.approx(4 / 3 * math.pi * rho ** 3, rel=5e-3)


def test_blob_cylinder_component_is_a_capsule():
    s, R, t, L = 1.0, 1.0, 0.25, 3.0
    rho = R * math.sqrt(1 - math.sqrt(t / s))
    (v,), _ = volumes(f"  - blob:\n      threshold: {t}\n      components:\n"
                      f"        - cylinder: {{base: [0, 0, 0], cap: [{L}, 0, 0], radius: {R}}}\n",
                      64)
    assert v == pytest.approx(math.pi * rho ** 2 * L + 4 / 3 * math.pi * rho ** 3, rel=5e-3)


def test_blob_sdl():
    sdl = gencompile.compile(doc("  - blob:\n      threshold: 0.6\n      sturm: true\n"
                                 "      components:\n"
                                 "        - sphere: {center: [0, 1, 0], radius: 2, strength: -1}\n"
                                 "        - cylinder: {base: 0, cap: [1, 0, 0], radius: 0.5}\n"))
    assert ("blob {\n  threshold 0.6\n  sphere { <0, 1, 0>, 2, strength -1 }\n"
            "  cylinder { <0, 0, 0>, <1, 0, 0>, 0.5, strength 1 }\n  sturm\n}") in sdl


@pytest.mark.parametrize("component, message", [
    ("{cylinder: {base: 1, cap: 1, radius: 1}}", "a blob cylinder's two ends are the same point"),
    ("{sphere: {radius: -1}}", "the radius must be positive"),
    ("{sphere: {center: 0}}", "missing key 'radius' in sphere"),
])
def test_bad_blob_components(component, message):
    with pytest.raises(GenCompileError, match=re.escape(message)) as e:
        gencompile.compile(doc(f"  - blob: {{components: [{component}]}}\n"))
    assert e.value.span.line == 3


@needs_povray
def test_isosurface_renders_like_the_sphere_it_describes(tmp_path):
    from gencompile.images import load_rgb, psnr
    light = "lights: [{location: [5, 8, -6], color: White}]\n"
    iso = gencompile.load_string(light + HEAD + "  - isosurface: {function: sqrt(x*x + y*y + z*z) "
                                 "- 0.8, max_gradient: 1.01, accuracy: 0.0001}\n"
                                 "    material: {pigment: [1, 0.5, 0.2]}\n", "i.yaml")
    hand = gencompile.load_string(light + HEAD + "  - sphere: {radius: 0.8}\n"
                                  "    material: {pigment: [1, 0.5, 0.2]}\n", "s.yaml")
    images = []
    for name, d in (("iso", iso), ("hand", hand)):
        gencompile.render(d, str(tmp_path / f"{name}.png"), width=160, height=120)
        images.append(load_rgb(str(tmp_path / f"{name}.png")))
    assert psnr(*images) >= 40


def test_openscad_spheres_are_openscads_polyhedra():
    scene = gencompile.build(doc("  - sphere: {radius: 2}\n"))
    ours = print_solids(scene, Quality(segments=8)).solids[0].manifold
    theirs = print_solids(scene, Quality(segments=8, openscad_spheres=True)).solids[0].manifold
    box = np.asarray(theirs.bounding_box())
    assert box[5] == pytest.approx(2 * math.cos(math.radians(22.5)))   # 4 rings, no poles
    assert box[3] == pytest.approx(2 * math.sin(math.radians(67.5)))   # a ring's vertex on x
    assert theirs.num_vert() == 32 and theirs.volume() != pytest.approx(ours.volume())


def test_a_hull_counts_its_members_triangles_against_the_limit():
    from gencompile.diagnostics import LimitError
    scene = gencompile.build(doc("  - hull:\n      - repeat: {i: {from: 1, to: 2000}}\n"
                                 "        sphere: {center: [i, 0, 0], radius: 1}\n"))
    with pytest.raises(LimitError, match="triangles"):
        print_solids(scene, Quality(segments=64), max_triangles=1_000_000)


def test_implicit_surfaces_inside_csg_and_generators():
    # a blob sphere (radius rho) minus the half y > 0, three times along x
    s, R, t = 2.0, 1.5, 0.5
    rho = R * math.sqrt(1 - math.sqrt(t / s))
    body = ("  - repeat: {i: {from: 0, to: 2}}\n    difference:\n"
            f"      - blob: {{threshold: {t}, components: [{{sphere: {{radius: {R}, strength: {s}}}}}]}}\n"
            "      - box: {corner1: [-2, 0, -2], corner2: 2}\n    translate: [4*i, 0, 0]\n")
    vs, _ = volumes(body, 48)
    assert len(vs) in (1, 3) and sum(vs) == pytest.approx(3 * 2 / 3 * math.pi * rho ** 3, rel=1e-2)
    (v,), ev = volumes("  - isosurface: {function: 'x*x + y*y + z*z', threshold: 0.64, open: true}\n"
                       "    scale: 2\n", 48)
    assert v == pytest.approx(8 * 4 / 3 * math.pi * 0.8 ** 3, rel=1e-2)
    assert any("open isosurface is meshed closed" in str(w) for w in ev.warnings)


def test_a_function_undefined_at_some_points_is_accepted_where_it_is_defined():
    # 1/(x - 0.5) has no value at x = 0.5; the SDL is written, POV-Ray samples around it
    sdl = gencompile.compile(doc("  - isosurface: {function: '1/(x - 0.5) + y'}\n"))
    assert "function { ((1 / (x - 0.5)) + y) }" in sdl
