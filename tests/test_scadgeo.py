"""OpenSCAD's geometry from data and its tessellation: per-object segments/fa/fs, DXF
drawings (the dxf profile, dxf_dim, dxf_cross) and surface() of PNG and DAT files. Meshes
by invariants (analytic values, OpenSCAD computing the same thing), the SDL they become,
and where the options are inherited."""
import math
import os
import shutil
import subprocess

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile.mesh import Quality, print_solids

from conftest import ROOT, requires

needs_openscad = requires(shutil.which("openscad") is None, "OpenSCAD is installed by `make test`")
OLD = os.path.join(ROOT, "tests", "corpus", "openscad", "Old")


def scene_file(tmp_path, text, name="t.yaml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return gencompile.load(str(path))


def solids(doc, segments=None):
    return [s.manifold for s in print_solids(gencompile.build(doc),
                                             Quality(segments=segments)).solids]


def vertex_count(m):
    return len(np.asarray(m.to_mesh().vert_properties))


# ---------------------------------------------------------------- segments, fa, fs


def test_openscad_segment_count_below_an_object_with_options():
    q = Quality(segments=64)
    node = type("N", (), {"tessellation": (0, 12.0, 2.0)})()
    # OpenSCAD's get_fragments_from_r: ceil(max(min(360/fa, 2 pi r/fs), 5))
    assert q.for_node(node).circle(11) == 30
    assert q.for_node(node).circle(4) == math.ceil(2 * math.pi * 4 / 2)
    assert q.for_node(node).circle(0.5) == 5
    own = type("N", (), {"tessellation": (7, None, None)})()
    assert q.for_node(own).circle(100) == 7
    unset = type("N", (), {"tessellation": (None, 30.0, None)})()
    assert q.for_node(unset).circle(5) == 64       # an inherited $fn > 0 wins over fa


def test_an_objects_segments_win_over_the_command_line_and_are_inherited(tmp_path):
    doc = scene_file(tmp_path, """
define:
  puck: {cylinder: {base: 0, cap: [0, 1, 0], radius: 1}}
objects:
  - cylinder: {base: 0, cap: [0, 1, 0], radius: 1}
    segments: 6
  - union:                             # through CSG and a definition's use
      - puck:
      - repeat: {k: [0, 1]}            # and a generator
        cylinder: {base: [3*k + 5, 0, 0], cap: [3*k + 5, 1, 0], radius: 1}
    segments: 10
  - linear_extrude:                    # and a sweep's profile
      height: 1
      profile: {circle: {radius: 1}}
    segments: 5
  - union:
      - cylinder: {base: 0, cap: [0, 1, 0], radius: 1}
        segments: 12                   # its own value wins over the union's
    segments: 3
  - puck:
""")
    a, b, c, d, e = solids(doc, segments=64)
    assert a.volume() == pytest.approx(6 / 2 * math.sin(2 * math.pi / 6), rel=1e-9)
    assert b.volume() == pytest.approx(3 * 10 / 2 * math.sin(2 * math.pi / 10), rel=1e-9)
    assert c.volume() == pytest.approx(5 / 2 * math.sin(2 * math.pi / 5), rel=1e-9)
    assert d.volume() == pytest.approx(12 / 2 * math.sin(2 * math.pi / 12), rel=1e-9)
    assert e.volume() == pytest.approx(64 / 2 * math.sin(2 * math.pi / 64), rel=1e-9)


def test_segments_zero_uses_fa_and_fs_as_example007_needs(tmp_path):
    # OpenSCAD's rotate_extrude($fn = 0, $fa = 12, $fs = 2) under -D $fn=64: 30 segments
    text = open(os.path.join(OLD, "example007.yaml"), encoding="utf-8").read()
    shutil.copy(os.path.join(OLD, "example007.dxf"), tmp_path)
    (ours,) = solids(scene_file(tmp_path, text), segments=64)
    without = text.replace("        segments: 0\n        fa: 12\n        fs: 2\n", "")
    assert without != text
    (at_64,) = solids(scene_file(tmp_path, without, "u.yaml"), segments=64)
    # OpenSCAD 2021.01's volume of the scene (tests/test_corpus.py compares the STL)
    assert ours.volume() == pytest.approx(3439.9615, rel=1e-5)
    assert abs(at_64.volume() / 3439.9615 - 1) > 1e-3


def test_sdl_samples_profiles_and_mesh2_at_the_objects_segments():
    sdl = gencompile.compile(gencompile.load_string("""
objects:
  - linear_extrude: {height: 1, profile: {circle: {radius: 1}}}
    segments: 6
  - rotate_extrude: {angle: 90, profile: {circle: {radius: 0.5}, translate: [2, 0, 0]}}
    segments: 8
""", "t.yaml"), "pov")
    assert "linear_spline 0, 1, 7," in sdl      # a prism of the hexagon, closed
    mesh2 = sdl[sdl.index("mesh2"):]
    same = gencompile.compile(gencompile.load_string("""
objects:
  - linear_extrude: {height: 1, profile: {circle: {radius: 1}}}
  - rotate_extrude: {angle: 90, profile: {circle: {radius: 0.5}, translate: [2, 0, 0]}}
""", "t.yaml"), "pov", options={"quality": Quality(segments=8)})
    assert mesh2 == same[same.index("mesh2"):]   # the mesh2 of --segments 8
    assert "linear_spline 0, 1, 9," in same


def test_a_definition_used_at_two_tessellations_is_two_definitions():
    sdl = gencompile.compile(gencompile.load_string("""
define:
  ring: {rotate_extrude: {angle: 180, profile: {circle: {radius: 0.5}, translate: [2, 0, 0]}}}
objects:
  - ring:
    segments: 6
  - ring:
    segments: 12
""", "t.yaml"), "pov")
    assert sdl.count("#declare") == 2
    counts = [int(part.split(",")[0]) for part in sdl.split("vertex_vectors {")[1:]]
    assert len(counts) == 2 and counts[0] < counts[1]


# ---------------------------------------------------------------- DXF


def _drawing(path):
    """A drawing with every entity kind OpenSCAD reads: a square of LINEs with a CIRCLE
    hole, an ARC closed by LINEs, an ELLIPSE; on three layers."""
    import ezdxf
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    for a, b in [((0, 0), (10, 0)), ((10, 0), (10, 10)), ((10, 10), (0, 10)), ((0, 10), (0, 0))]:
        msp.add_line(a, b, dxfattribs={"layer": "box"})
    msp.add_circle((5, 5), 2, dxfattribs={"layer": "box"})
    msp.add_arc((20, 0), 4, 0, 180, dxfattribs={"layer": "arch"})
    msp.add_line((16, 0), (24, 0), dxfattribs={"layer": "arch"})
    msp.add_ellipse((0, 30), major_axis=(6, 0), ratio=0.5, dxfattribs={"layer": "oval"})
    doc.saveas(path)


@needs_openscad
def test_dxf_layers_extrude_as_openscad_imports_them(tmp_path):
    _drawing(tmp_path / "d.dxf")
    (tmp_path / "d.scad").write_text(
        'linear_extrude(height = 3) import(file = "d.dxf", layer = "box");\n'
        'translate([0, 0, 5]) linear_extrude(height = 2) import(file = "d.dxf", layer = "arch", '
        'origin = [1, 2], scale = 1.5);\n'
        'translate([0, 0, 10]) linear_extrude(height = 1) import(file = "d.dxf", layer = "oval");\n')
    subprocess.run(["openscad", "-D", "$fn=24", "-o", str(tmp_path / "ref.stl"), "d.scad"],
                   cwd=tmp_path, check=True, capture_output=True, timeout=300)
    theirs = trimesh.load(str(tmp_path / "ref.stl"))
    doc = scene_file(tmp_path, """
objects:
  - union:
      - linear_extrude: {height: 3, profile: {dxf: {file: d.dxf, layer: box}}}
      - linear_extrude:
          height: 2
          profile: {dxf: {file: d.dxf, layer: arch, origin: [1, 2], scale: 1.5}}
        translate: [0, 0, 5]
      - linear_extrude: {height: 1, profile: {dxf: {file: d.dxf, layer: oval}}}
        translate: [0, 0, 10]
""")
    (ours,) = solids(doc, segments=24)
    # OpenSCAD 2021's 2D geometry rounds points (to 1/256 at this size): 1e-4 of volume
    assert ours.volume() == pytest.approx(theirs.volume, rel=5e-4)
    assert np.allclose(np.asarray(ours.bounding_box()).reshape(2, 3), theirs.bounds, atol=1e-2)
    assert ours.genus() == -1        # three parts, the box with a hole: 1 - 2
    # the comparison tells a wrong scale
    text = (tmp_path / "t.yaml").read_text()
    (off,) = solids(scene_file(tmp_path, text.replace("scale: 1.5", "scale: 1.52"), "w.yaml"),
                    segments=24)
    assert abs(off.volume() / theirs.volume - 1) > 5e-3


def test_a_polyline_bulge_is_an_arc(tmp_path):
    import ezdxf
    doc = ezdxf.new("R2010")
    b = math.tan(math.radians(180) / 4)         # a half circle of radius 1 from (2, 0) to (0, 0)
    doc.modelspace().add_lwpolyline([(0, 0, 0), (0, -2, 0), (2, -2, 0), (2, 0, b)], format="xyb",
                                    close=True)
    doc.saveas(tmp_path / "p.dxf")
    (m,) = solids(scene_file(tmp_path, "objects:\n  - linear_extrude: {height: 1, profile: "
                                       "{dxf: {file: p.dxf}}}\n"), segments=64)
    half_64gon = 64 / 4 * math.sin(2 * math.pi / 64)
    # points snap to OpenSCAD's 0.001 grid
    assert m.volume() == pytest.approx(4 + half_64gon, rel=1e-4)
    assert np.asarray(m.bounding_box())[4] == pytest.approx(1)   # the arc's top at y = 1


def test_blocks_are_expanded_and_an_open_path_closed_on_request():
    # example013: four INSERTs of one block; example007's "dorn": open along the axis
    from gencompile import dxf
    from gencompile.sources import SourceFile

    def source(name):
        path = os.path.join(OLD, name)
        return SourceFile(name, path, open(path, "rb").read())
    (loop,) = dxf.loops(source("example013.dxf"), None, (0, 0), 1, lambda r: 8)
    assert len(loop) == 20           # four copies of the block's five lines, placed
    with pytest.raises(dxf.DxfError, match="left open"):
        dxf.loops(source("example007.dxf"), "dorn", (0, 0), 1, lambda r: 8)
    (dorn,) = dxf.loops(source("example007.dxf"), "dorn", (0, 0), 1, lambda r: 8, close=True)
    assert len(dorn) == 9


def _area(c):
    x, y = c[:, 0], c[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def test_dxf_dim_and_dxf_cross_read_the_drawing_as_openscad(tmp_path):
    shutil.copy(os.path.join(OLD, "example009.dxf"), tmp_path)
    doc = scene_file(tmp_path, """
params:
  bodywidth: {dxf_dim: {file: example009.dxf, name: bodywidth}}
  fanwidth: {dxf_dim: {file: example009.dxf, name: fanwidth}}
  platewidth: {dxf_dim: {file: example009.dxf, name: platewidth}}
  fanrot: {dxf_dim: {file: example009.dxf, name: fanrot}}
  centre: {dxf_cross: {file: example009.dxf, layer: fan_side_center}}
  moved: {dxf_cross: {file: example009.dxf, layer: fan_side_center, origin: [1, 2], scale: 2}}
objects: []
""")
    p = gencompile.build(doc).params
    # OpenSCAD 2021.01's echo() of the same calls
    assert p["bodywidth"] == 22 and p["fanwidth"] == 20 and p["platewidth"] == 2
    assert p["fanrot"] == pytest.approx(57.5288, abs=1e-4)
    assert p["centre"] == pytest.approx([0, -40]) and p["moved"] == pytest.approx([-2, -84])


def test_the_dxf_is_a_dependency_of_the_output(tmp_path):
    _drawing(tmp_path / "d.dxf")
    (tmp_path / "t.yaml").write_text(
        "objects:\n  - linear_extrude: {height: 1, profile: {dxf: {file: d.dxf, layer: box}}}\n",
        encoding="utf-8")
    result = gencompile.compile_result(str(tmp_path / "t.yaml"), "stl")
    assert str(tmp_path / "d.dxf") in [p for p, _ in result.dependencies]


# ---------------------------------------------------------------- surface


def _image(path):
    from PIL import Image
    a = np.zeros((3, 4, 3), np.uint8)
    a[0, 0], a[1, 2], a[2, 3] = [255, 0, 0], [0, 255, 0], [10, 20, 200]
    Image.fromarray(a).save(path)
    return a


@needs_openscad
def test_a_colour_png_surface_is_openscads_solid(tmp_path):
    from PIL import Image
    _image(tmp_path / "s.png")
    grey16 = (np.arange(12).reshape(3, 4) * 5000 + 77).astype(np.uint16)
    Image.fromarray(grey16).save(tmp_path / "g.png")       # 16 bits: lodepng's high byte
    (tmp_path / "s.scad").write_text('surface("s.png", center = true);\n'
                                     'translate([10, 0, 0]) surface("s.png");\n'
                                     'translate([0, 10, 0]) surface("g.png");\n')
    subprocess.run(["openscad", "-o", str(tmp_path / "ref.stl"), "s.scad"], cwd=tmp_path,
                   check=True, capture_output=True, timeout=300)
    theirs = trimesh.load(str(tmp_path / "ref.stl"))
    doc = scene_file(tmp_path, "objects:\n  - union:\n      - surface: {file: s.png, center: true}\n"
                               "      - surface: {file: s.png}\n        translate: [10, 0, 0]\n"
                               "      - surface: {file: g.png}\n        translate: [0, 10, 0]\n")
    (ours,) = solids(doc)
    assert ours.volume() == pytest.approx(theirs.volume, rel=1e-6)
    assert np.allclose(np.asarray(ours.bounding_box()).reshape(2, 3), theirs.bounds, atol=1e-4)


def test_surface_heights_grey_weights_invert_and_dat_files(tmp_path):
    from gencompile import surfaces
    from gencompile.sources import SourceFile
    a = _image(tmp_path / "s.png")
    png = SourceFile("s.png", str(tmp_path / "s.png"), (tmp_path / "s.png").read_bytes())
    grey = a.astype(float) @ [0.2126, 0.7152, 0.0722]
    assert np.allclose(surfaces.heights(png, False), 100 / 255 * grey[::-1])
    assert np.allclose(surfaces.heights(png, True), 100 - 100 / 255 * grey[::-1])
    dat = SourceFile("h.dat", "h.dat", b"# a comment\n1 2 3\n\n4 5\n")
    h = surfaces.heights(dat, False)
    assert h.tolist() == [[1, 2, 3], [4, 5, 0]]          # missing values are 0, row 0 at y = 0
    v, t = surfaces.solid(h, False)
    m = trimesh.Trimesh(v, t)
    assert m.is_watertight and m.is_winding_consistent
    # the bottom one below the lowest height (here 0): z = -1; cells of four triangles
    assert m.bounds[0][2] == -1 and m.volume > 0
    assert m.volume == pytest.approx(sum(_cell_volume(h, i, j) for i in range(1) for j in range(2)))


def _cell_volume(h, i, j):
    """A cell's volume above z = -1: four triangles about the centre at the corners' mean."""
    c = [h[i, j], h[i, j + 1], h[i + 1, j + 1], h[i + 1, j]]
    mid = sum(c) / 4
    return sum((c[k] + c[(k + 1) % 4] + mid) / 3 + 1 for k in range(4)) / 4
