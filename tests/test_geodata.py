"""Shapes made from data: text, polyhedron, mesh import, height_field; the `file` field
read through the scene's Sources; the batch cache redoing a scene whose files changed."""
import io
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
import trimesh
from PIL import Image

import gencompile
from gencompile import ir
from gencompile.diagnostics import GenCompileError
from gencompile.images import psnr
from gencompile.mesh import Evaluator, Quality

from conftest import ROOT, requires

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
CAMERA = "camera: {location: [0.5, 2, -1.5], look_at: [0.5, 0.2, 0.5]}\n" \
         "lights: [{location: [-3, 8, -4]}]\n"
TIMROM = "/usr/share/povray-3.7/include/timrom.ttf"


def write(folder, text, name="scene.yaml") -> str:
    p = os.path.join(str(folder), name)
    with open(p, "w", encoding="utf-8") as f:
        f.write(text)
    return p


def solid(path, index=0, quality=Quality()):
    """The manifold3d solid of top-level object `index` of a scene file."""
    scene = gencompile.build(path)
    return Evaluator(scene, quality).solid(scene.objects[index])


def render(sdl) -> np.ndarray:
    from gencompile.povray import render_sdl
    out = render_sdl(sdl, None, 160, 120, "normal")
    return np.asarray(Image.open(io.BytesIO(out.data)).convert("RGB"), dtype=float)


def native_and_mesh_psnr(path, kind) -> float:
    """PSNR between POV-Ray's render of its native object and of gencompile's mesh2."""
    native = gencompile.compile(path, "pov")
    meshed = gencompile.compile(path, "pov", options={"lower_to_mesh": [kind],
                                                     "quality": Quality(segments=64)})
    assert native != meshed and "mesh2 {" in meshed and "mesh2 {" not in native
    return psnr(render(native), render(meshed))


# ------------------------------------------------------------------ the file field

def test_a_file_field_is_read_once_through_the_scenes_sources(tmp_path):
    shutil.copy(os.path.join(ROOT, "examples", "data", "icosphere.stl"), tmp_path / "ball.stl")
    path = write(tmp_path, "objects:\n" + "  - mesh: {file: ball.stl}\n" * 3)
    scene = gencompile.build(path)
    files = [o.file for o in scene.objects]
    assert files[0] is files[1] is files[2]                 # read once
    assert files[0].name == "ball.stl" and files[0].path == str(tmp_path / "ball.stl")
    assert files[0].data == (tmp_path / "ball.stl").read_bytes()
    deps = gencompile.compile_result(path, "stl").dependencies
    assert [d[0] for d in deps] == [os.path.realpath(path), str(tmp_path / "ball.stl")]


def test_a_file_field_stays_inside_the_scenes_folder(tmp_path):
    (tmp_path / "scene").mkdir()
    shutil.copy(os.path.join(ROOT, "examples", "data", "icosphere.stl"), tmp_path / "out.stl")
    os.symlink(tmp_path / "out.stl", tmp_path / "scene" / "link.stl")
    for name in ("../out.stl", "link.stl", str(tmp_path / "out.stl")):
        path = write(tmp_path / "scene", f"objects:\n  - mesh: {{file: '{name}'}}\n")
        with pytest.raises(GenCompileError, match="outside the scene's folder") as e:
            gencompile.build(path)
        assert (e.value.span.line, e.value.span.column) == (2, 18)
    text = "objects:\n  - mesh: {file: ball.stl}\n"
    with pytest.raises(GenCompileError, match="cannot read files"):
        gencompile.build(gencompile.load_string(text, "t.yaml"))


def test_a_file_field_has_the_size_limit(tmp_path):
    shutil.copy(os.path.join(ROOT, "examples", "data", "icosphere.stl"), tmp_path / "ball.stl")
    path = write(tmp_path, "objects:\n  - mesh: {file: ball.stl}\n")
    limits = gencompile.Limits(max_file_bytes=1000)
    with pytest.raises(GenCompileError, match="limited to 1000"):
        gencompile.build(gencompile.load(path, limits), limits=limits)


# ------------------------------------------------------------------ polyhedron

PYRAMID = ("  - polyhedron:\n      points: [[10, 0, 0], [0, 10, 0], [-10, 0, 0], [0, -10, 0], "
           "[0, 0, 10]]\n      faces: {faces}\n")
FACES = [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3]]


def test_polyhedron_is_the_solid_its_faces_close(tmp_path):
    # OpenSCAD's example011: a square pyramid, base diagonal 20, height 10
    man = solid(write(tmp_path, "objects:\n" + PYRAMID.format(faces=FACES)))
    assert man.volume() == pytest.approx(200 * 10 / 3) and man.genus() == 0
    # the same faces all turned the other way: the same solid
    flipped = [f[::-1] for f in FACES]
    assert solid(write(tmp_path, "objects:\n" + PYRAMID.format(faces=flipped))).volume() \
        == pytest.approx(200 * 10 / 3)


def test_face_indices_written_as_whole_floats_are_the_same_indices(tmp_path):
    # the schema's integer accepts 1.0 (JSON Schema's rule); it once reached the
    # expansion as a float and crashed it
    floats = [[float(i) for i in f] for f in FACES]
    ints_sdl = gencompile.compile(write(tmp_path, CAMERA + "objects:\n" + PYRAMID.format(faces=FACES)))
    floats_sdl = gencompile.compile(write(tmp_path, CAMERA + "objects:\n" + PYRAMID.format(faces=floats)))
    assert floats_sdl == ints_sdl
    assert solid(write(tmp_path, "objects:\n" + PYRAMID.format(faces=floats))).volume() \
        == pytest.approx(200 * 10 / 3)


def test_a_concave_face_is_triangulated_in_its_plane(tmp_path):
    # an L-shaped prism: two concave faces of six points
    ell = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
    pts = [[x, y, 0] for x, y in ell] + [[x, y, 3] for x, y in ell]
    faces = [list(range(5, -1, -1)), list(range(6, 12))] + \
        [[i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6] for i in range(6)]
    text = f"objects:\n  - polyhedron: {{points: {pts}, faces: {faces}}}\n"
    man = solid(write(tmp_path, text))
    assert man.volume() == pytest.approx(3 * 3) and man.genus() == 0


@pytest.mark.parametrize("faces, message", [
    (FACES[:-1], "not closed: the edge 3-0 of face 0 belongs to no other face"),
    ([FACES[0], FACES[1][::-1]] + FACES[2:], "faces 0 and 1 both run the edge 0-1 the same way"),
    ([[0, 1, 5]] + FACES[1:], "face 0 refers to point 5, but there are 5 points"),
    ([[0, 1, 1, 2]] + FACES[1:], "face 0 lists a point twice"),
])
def test_a_bad_polyhedron_is_an_error_at_its_faces(tmp_path, faces, message):
    with pytest.raises(GenCompileError, match=message) as e:
        gencompile.build(write(tmp_path, "objects:\n" + PYRAMID.format(faces=faces)))
    assert (e.value.span.line, e.value.span.column) == (4, 14)


def test_polyhedron_in_sdl_is_mesh2_and_renders_in_csg(tmp_path):
    text = CAMERA + "objects:\n  - difference:\n    - polyhedron: {points: [[0,0,0],[1,0,0]," \
        "[0,1,0],[0,0,1]], faces: [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]}\n" \
        "    - sphere: {radius: 0.3}\n"
    sdl = gencompile.compile(write(tmp_path, text), "pov")
    assert "difference {\n  mesh2 {\n    // polyhedron, as a mesh" in sdl and "inside_vector" in sdl


# ------------------------------------------------------------------ mesh import

@pytest.mark.parametrize("fmt", ["stl", "obj", "3mf", "glb"])
def test_an_exported_solid_imports_where_it_was(tmp_path, fmt):
    box = "objects:\n  - box: {corner1: [0, 0, 0], corner2: [1, 2, 3]}\n    rotate: [10, 20, 30]\n"
    src = write(tmp_path, box, "box.yaml")
    gencompile.compile_to_file(src, str(tmp_path / f"box.{fmt}"), fmt)
    a = solid(src)
    b = solid(write(tmp_path, f"objects:\n  - mesh: {{file: box.{fmt}}}\n"))
    assert b.volume() == pytest.approx(6.0, rel=1e-5)
    assert np.allclose(a.bounding_box(), b.bounding_box(), atol=1e-5)


def test_an_imported_mesh_takes_part_in_csg_and_generators(tmp_path):
    shutil.copy(os.path.join(ROOT, "examples", "data", "icosphere.stl"), tmp_path / "ball.stl")
    ball = trimesh.load(tmp_path / "ball.stl").volume
    text = ("objects:\n  - difference:\n    - mesh: {file: ball.stl}\n"
            "    - box: {corner1: [0, -1, -1], corner2: [1, 1, 1]}\n"
            "  - repeat: {k: {from: 1, to: 3}}\n    mesh: {file: ball.stl}\n"
            "    translate: [2*k, 0, 0]\n")
    path = write(tmp_path, text)
    assert solid(path, 0).volume() == pytest.approx(ball / 2, rel=1e-6)   # symmetric in x
    assert solid(path, 1).volume() == pytest.approx(3 * ball, rel=1e-6)


def test_an_open_mesh_is_refused_or_repaired(tmp_path):
    box = trimesh.creation.box((1, 1, 1))
    open_box = trimesh.Trimesh(box.vertices, box.faces[:-1], process=False)   # one hole
    open_box.export(tmp_path / "open.stl")
    path = write(tmp_path, "objects:\n  - mesh: {file: open.stl}\n")
    with pytest.raises(GenCompileError, match="open.stl is not a closed manifold solid: it "
                       "has open edges.*repair: true") as e:
        gencompile.build(path)
    assert (e.value.span.line, e.value.span.column) == (2, 18)
    repaired = write(tmp_path, "objects:\n  - mesh: {file: open.stl, repair: true}\n", "r.yaml")
    assert solid(repaired).volume() == pytest.approx(1.0)


# ------------------------------------------------------------------ height_field

def test_a_height_field_from_a_function_is_the_solid_under_it(tmp_path):
    text = "objects:\n  - height_field: {function: '0.2 + 0.3*x + 0.1*z', resolution: 9}\n"
    man = solid(write(tmp_path, text))
    # a plane is exact on the grid: the volume is the mean height over the unit square
    assert man.volume() == pytest.approx(0.2 + 0.15 + 0.05) and man.genus() == 0
    lo = np.array(man.bounding_box()[:3])
    hi = np.array(man.bounding_box()[3:])
    assert np.allclose(lo, 0) and np.allclose(hi, [1, 0.6, 1])


def test_a_height_field_from_a_png_reads_povrays_conventions(tmp_path):
    # 16-bit gray rising with x (to the right) and towards the top of the image
    h = np.add.outer(np.linspace(0.4, 0.0, 5), np.linspace(0.0, 0.4, 5))     # row 0 on top
    Image.fromarray(np.round(h * 65535).astype(np.uint16)).save(tmp_path / "ramp.png")
    man = solid(write(tmp_path, "objects:\n  - height_field: {file: ramp.png}\n"))
    assert man.volume() == pytest.approx(0.4, rel=1e-4)
    # the top row of the image stands at z = 1: the highest corner is x = 1, z = 1
    v = man.to_mesh().vert_properties[:, :3]
    top = v[np.argmax(v[:, 1])]
    assert np.allclose(top, [1, 0.8, 1], atol=1e-4)


@needs_povray
def test_povrays_height_field_and_the_mesh_agree(tmp_path):
    # zero on the border (POV-Ray draws no walls; the mesh is closed by walls there), high
    # towards x = 1 and the image's top row (z = 1): a flip of either axis would show
    x, z = np.linspace(0, 1, 33), np.linspace(1, 0, 33)           # row 0 on top
    h = 0.7 * np.outer(np.sin(np.pi * z), np.sin(np.pi * x)) * (0.2 + 0.8 * np.outer(z, x))
    Image.fromarray(np.round(h * 255).astype(np.uint8)).save(tmp_path / "hill.png")
    text = CAMERA + "objects:\n  - height_field: {file: hill.png}\n" \
        "    material: {pigment: [0.9, 0.7, 0.3]}\n"
    path = write(tmp_path, text)
    assert 'height_field {\n  png "' + str(tmp_path / "hill.png") in gencompile.compile(path)
    assert native_and_mesh_psnr(path, "height_field") >= 40     # measured 45.9 dB
    # POV-Ray reading the image upside down would be a different field: the comparison
    # can tell
    meshed = render(gencompile.compile(path, options={"lower_to_mesh": ["height_field"]}))
    Image.fromarray(np.round(h[::-1] * 255).astype(np.uint8)).save(tmp_path / "hill.png")
    assert psnr(render(gencompile.compile(path)), meshed) < 35


# ------------------------------------------------------------------ text

def _exact_area(text, size):
    """The area of the glyph outlines, exactly (fontTools' AreaPen integrates the curves)."""
    from fontTools.pens.areaPen import AreaPen
    from gencompile import fonts
    from gencompile.sources import SourceFile

    font = fonts.font_of(SourceFile("timrom.ttf", TIMROM, open(TIMROM, "rb").read()))
    total = 0.0
    for ch in text.replace(" ", ""):
        pen = AreaPen(font.glyphs)
        font.glyphs[font.cmap[ord(ch)]].draw(pen)
        total += abs(pen.value)      # no glyph of these overlaps another
    return total / font.upm ** 2 * size ** 2


def test_text_is_the_glyph_outlines_extruded(tmp_path):
    text = "objects:\n  - text: {text: 'Hello gb', font: timrom.ttf, size: 2, depth: 0.5}\n"
    path = write(tmp_path, text)
    exact = _exact_area("Hello gb", 2) * 0.5
    coarse = solid(path, quality=Quality(segments=16)).volume()
    fine = solid(path, quality=Quality(segments=128)).volume()
    assert abs(fine - exact) < 0.002 * exact
    assert abs(fine - exact) < abs(coarse - exact)     # curves converge as sampling grows
    lo, hi = np.array(solid(path).bounding_box()).reshape(2, 3)
    assert lo[2] == pytest.approx(0) and hi[2] == pytest.approx(0.5)    # z from 0 to depth
    assert lo[1] < -0.1                                 # 'g' below the baseline
    assert lo[0] == pytest.approx(0, abs=1e-9)          # the first outline starts at x = 0


def test_text_alignment_and_spacing(tmp_path):
    def box(args):
        path = write(tmp_path, "objects:\n  - text: {text: 'AVA', font: timrom.ttf, " + args + "}\n")
        return np.array(solid(path).bounding_box()).reshape(2, 3)
    left = box("halign: left")
    right = box("halign: right")
    centre = box("halign: center, valign: center")
    width = right[1, 0] - right[0, 0]
    assert right[1, 0] < 0.05 and left[0, 0] >= 0 and width == pytest.approx(left[1, 0] - left[0, 0])
    assert centre[0, 1] == pytest.approx(-centre[1, 1], abs=1e-6)       # valign center
    assert box("valign: top")[1, 1] == pytest.approx(0, abs=1e-6)
    assert box("valign: bottom")[0, 1] == pytest.approx(0, abs=1e-6)
    wide = box("spacing: 1.5")
    assert wide[1, 0] - wide[0, 0] > 1.3 * (left[1, 0] - left[0, 0])


def test_text_in_sdl_is_povrays_text(tmp_path):
    path = write(tmp_path, "objects:\n  - text: {text: 'a \"q\" \\ b', font: timrom.ttf, "
                 "size: 2, depth: 0.5, halign: center}\n")
    sdl = gencompile.compile(path)
    assert 'ttf "timrom.ttf" "a \\"q\\" \\\\ b" 0.25, 0' in sdl and "scale 2" in sdl
    spaced = gencompile.compile(write(tmp_path, "objects:\n  - text: {text: 'ab', font: "
                                      "timrom.ttf, spacing: 2}\n", "s.yaml"))
    assert spaced.count("text { ttf") == 2            # each glyph where the layout puts it


def test_a_font_from_the_scenes_folder(tmp_path):
    shutil.copy(TIMROM, tmp_path / "mine.ttf")
    path = write(tmp_path, "objects:\n  - text: {text: 'x', font: mine.ttf}\n")
    assert f'ttf "{tmp_path / "mine.ttf"}"' in gencompile.compile(path)
    assert solid(path).volume() > 0


LIBERATION = os.path.join(ROOT, "tests", "corpus", "openscad", "Parametric",
                          "LiberationSans-Regular.ttf")


@needs_povray
@pytest.mark.parametrize("font, string, extra", [
    ("timrom.ttf", "AVATAR g", ""),                  # kerning pairs (measured 55 dB)
    ("timrom.ttf", "AVATAR g", ", spacing: 1.3"),    # one text object per glyph (58 dB)
    ("mine.ttf", "e\\u00e9e \\u263a", ""),           # a composite glyph, charset utf8 (47 dB)
])
def test_povrays_text_and_the_mesh_agree(tmp_path, font, string, extra):
    shutil.copy(LIBERATION, tmp_path / "mine.ttf")
    text = ("camera: {location: [1.6, 0.3, -3], look_at: [1.6, 0.3, 0]}\n"
            "lights: [{location: [5, 10, -10]}]\n"
            f'objects:\n  - text: {{text: "{string}", font: {font}, depth: 0.3{extra}}}\n'
            "    rotate: [-20, 0, 0]\n    material: {pigment: [1, 0.5, 0]}\n")
    path = write(tmp_path, text)
    # POV-Ray's placement (the first glyph's side bearing dropped, kerning, its reading of
    # composite glyphs) is what gencompile's layout follows: without the kerning the
    # first case is 18 dB away, with the first glyph's bearing kept 35 dB
    assert native_and_mesh_psnr(path, "text") >= 45


# ------------------------------------------------------------------ the batch cache

def test_the_batch_redoes_a_scene_whose_mesh_file_changed(tmp_path):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    box = trimesh.creation.box((1, 1, 1))
    box.export(scenes / "part.stl")
    write(scenes, "objects:\n  - mesh: {file: part.stl}\n", "part.yaml")
    out = tmp_path / "out"

    def batch():
        r = subprocess.run([sys.executable, "-m", "gencompile.cli", "batch", str(scenes),
                            "--out", str(out), "--targets", "stl", "--jobs", "1"],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        return r.stdout

    assert "1 made, 0 cached" in batch()
    assert "0 made, 1 cached" in batch()
    trimesh.creation.box((2, 1, 1)).export(scenes / "part.stl")
    assert "1 made, 0 cached" in batch()
    assert trimesh.load(out / "part.stl").volume == pytest.approx(2.0)
    assert "0 made, 1 cached" in batch()


def test_literal_runs_of_data_shapes_expand_one_by_one_where_they_must(tmp_path):
    # 20 siblings differing only in numbers are a literal run; a polyhedron's points and
    # faces, a text's size are one value per object, so such runs expand member by member
    tet = "  - polyhedron: {{points: [[0,0,0],[1,0,0],[0,1,0],[0,0,{h}]], " \
          "faces: [[0,1,2],[0,3,1],[0,2,{k}],[1,3,2]]}}\n"
    text = "objects:\n" + "".join(tet.format(h=i + 1, k=3) for i in range(20)) + \
        "".join(f"  - text: {{text: a, font: timrom.ttf, size: {i + 1}}}\n" for i in range(20))
    scene = gencompile.build(write(tmp_path, text))
    assert [type(o).__name__ for o in scene.objects] == ["Polyhedron"] * 20 + ["Text"] * 20
    assert [float(o.points[3][2]) for o in scene.objects[:20]] == list(range(1, 21))
    bad = "objects:\n" + "".join(tet.format(h=1, k=3 if i != 7 else 4) for i in range(20))
    with pytest.raises(GenCompileError, match="face 2 refers to point 4") as e:
        gencompile.build(write(tmp_path, bad, "bad.yaml"))
    assert e.value.span.line == 9


def test_repair_turns_faces_and_closes_holes(tmp_path):
    box = trimesh.creation.box((1, 2, 3))
    f = box.faces.copy()
    f[3] = f[3][::-1]                                       # one face turned round
    trimesh.Trimesh(box.vertices, f[:-2], process=False).export(tmp_path / "bad.stl")  # a hole
    path = write(tmp_path, "objects:\n  - mesh: {file: bad.stl}\n")
    with pytest.raises(GenCompileError, match="not oriented consistently"):
        gencompile.build(path)
    inside_out = trimesh.Trimesh(box.vertices, box.faces[:, ::-1], process=False)
    inside_out.export(tmp_path / "inv.stl")
    with pytest.raises(GenCompileError, match="inside out"):
        gencompile.build(write(tmp_path, "objects:\n  - mesh: {file: inv.stl}\n", "i.yaml"))
    for name in ("bad.stl", "inv.stl"):
        fixed = write(tmp_path, f"objects:\n  - mesh: {{file: {name}, repair: true}}\n", "r.yaml")
        assert solid(fixed).volume() == pytest.approx(6.0)
