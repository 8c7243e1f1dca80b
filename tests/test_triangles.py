"""triangle, smooth_triangle and mesh2: POV-Ray's own objects in SDL; a closed mesh2 is a
solid on the mesh targets; open surfaces are double-sided for viewers, left out for
printing and refused in CSG there."""
import io
import json
import shutil
import struct
import subprocess

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile import ir
from gencompile.diagnostics import GenCompileError

from conftest import ROOT, requires
from test_corpus import sdl_psnr

HEAD = "camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\nobjects:\n"
OCTAHEDRON = ("      vertices: [[1, 0, 0], [0, 0, 1], [-1, 0, 0], [0, 0, -1], [0, 1, 0], [0, -1, 0]]\n"
              "      faces: [[4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3], [5, 0, 1], [5, 1, 2],"
              " [5, 2, 3], [5, 3, 0]]\n")
SHEET = ("      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n"
         "      faces: [[0, 1, 2], [0, 2, 3]]\n")
needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")


def doc(body):
    return gencompile.load_string(HEAD + body, "t.yaml")


def test_triangles_are_povrays_own_objects():
    sdl = gencompile.compile(doc(
        "  - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}\n"
        "  - smooth_triangle: {corner1: [0, 0, 0], normal1: z, corner2: [1, 0, 0], "
        "normal2: [1, 0, 1], corner3: [0, 1, 0], normal3: [0, 1, 1]}\n"))
    assert "triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }" in sdl
    assert ("smooth_triangle { <0, 0, 0>, <0, 0, 1>, <1, 0, 0>, <1, 0, 1>, <0, 1, 0>, "
            "<0, 1, 1> }") in sdl


def test_a_generator_of_triangles_is_one_instance_set():
    d = doc("  - repeat: {k: {from: 1, to: 3}}\n"
            "    triangle: {corner1: [k, 0, 0], corner2: [k, 1, 0], corner3: [k, 0, 1]}\n")
    (inst,) = gencompile.build(d).objects
    assert isinstance(inst, ir.InstanceSet) and isinstance(inst.template, ir.Triangle)
    assert "triangle { <3, 0, 0>, <3, 1, 0>, <3, 0, 1> }" in gencompile.compile(d)


def test_mesh2_writes_its_arrays_and_an_inside_when_closed():
    closed = gencompile.compile(doc("  - mesh2:\n" + OCTAHEDRON))
    assert "vertex_vectors { 6," in closed and "face_indices { 8," in closed
    assert "inside_vector <0, 0, 1>" in closed
    sheet = gencompile.compile(doc("  - mesh2:\n" + SHEET
                                   + "      normals: [[0, 0, 1], [0, 0, 1], [0, 1, 1], [1, 0, 1]]\n"
                                   + "      normal_indices: [[0, 1, 2], [0, 2, 3]]\n"))
    assert "inside_vector" not in sheet                      # an open surface has no inside
    assert "normal_vectors { 4," in sheet and "normal_indices { 2," in sheet
    given = gencompile.compile(doc("  - mesh2:\n" + SHEET + "      inside_vector: y\n"))
    assert "inside_vector <0, 1, 0>" in given


@pytest.mark.parametrize("flip", [False, True])
def test_a_closed_mesh2_is_the_solid_it_encloses(flip):
    body = OCTAHEDRON
    if flip:    # every face turned inward: the same solid
        body = body.replace("[4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3], [5, 0, 1], [5, 1, 2], "
                            "[5, 2, 3], [5, 3, 0]",
                            "[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [1, 0, 5], [2, 1, 5], "
                            "[3, 2, 5], [0, 3, 5]")
    result = gencompile.compile_result(doc("  - mesh2:\n" + body), "stl")
    m = trimesh.load(io.BytesIO(result.output), file_type="stl")
    assert result.warnings == []
    assert m.is_watertight and m.euler_number == 2            # closed, genus 0
    assert m.volume == pytest.approx(4 / 3, rel=1e-6)         # the octahedron |x|+|y|+|z| <= 1


def test_a_closed_mesh2_takes_part_in_csg():
    # the octahedron minus the half-space y > 0 (a box over it): half of 4/3
    body = ("  - difference:\n      - mesh2:\n" + OCTAHEDRON.replace("      ", "          ")
            + "      - box: {corner1: [-2, 0, -2], corner2: [2, 2, 2]}\n")
    m = trimesh.load(io.BytesIO(gencompile.compile(doc(body), "stl")), file_type="stl")
    assert m.is_watertight and m.volume == pytest.approx(2 / 3, rel=1e-6)


def test_open_surfaces_are_left_out_of_prints_with_a_warning():
    body = ("  - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}\n"
            "  - mesh2:\n" + SHEET + "  - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}\n")
    result = gencompile.compile_result(doc(body), "stl")
    assert [(w.message, w.span.line) for w in result.warnings] == [
        ("a triangle is an open surface and has no solid to print; it is left out", 3),
        ("this mesh2 (its faces do not close into a solid) is an open surface and has no "
         "solid to print; it is left out", 4)]
    assert len(result.output) == 84 + 50 * 12                 # the box alone
    with pytest.raises(GenCompileError, match="open surface"):
        gencompile.compile(doc(body), "stl", options={"strict": True})


@pytest.mark.parametrize("target", ["stl", "glb"])
def test_an_open_surface_in_csg_is_refused_on_mesh_targets(target):
    body = ("  - difference:\n      - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}\n"
            "      - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}\n")
    with pytest.raises(GenCompileError) as e:
        gencompile.compile(doc(body), target)
    assert e.value.message.startswith("a triangle is an open surface with no inside")
    assert (e.value.span.line, e.value.span.column) == (5, 9)
    assert "triangle {" in gencompile.compile(doc(body))      # POV-Ray draws it in CSG


def _glb_json(data: bytes) -> dict:
    length = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + length])


def test_viewers_get_open_surfaces_double_sided_with_their_normals():
    body = ("  - smooth_triangle: {corner1: [0, 0, 0], normal1: [0, 0, -1], corner2: [1, 0, 0], "
            "normal2: [0, 0, -1], corner3: [0, 1, 0], normal3: [0, 0.6, -0.8]}\n"
            "    material: Red\n"
            "  - mesh2:\n" + OCTAHEDRON + "    material: Blue\n"
            "    translate: [3, 0, 0]\n")
    scene = gencompile.build(doc(body))
    from gencompile.display import display_parts
    tri, octa = display_parts(scene).parts
    assert tri.double_sided and not octa.double_sided
    # the given normals, and a winding that agrees with them (POV-Ray's frame)
    given = {(0, 0, 0): (0, 0, -1), (1, 0, 0): (0, 0, -1), (0, 1, 0): (0, 0.6, -0.8)}
    for v, n in zip(tri.vertices, tri.normals):
        np.testing.assert_allclose(n, given[tuple(np.round(v, 9) + 0.0)], atol=1e-12)
    a, b, c = tri.vertices[tri.triangles[0]]
    assert np.dot(np.cross(b - a, c - a), [0, 0, -1]) > 0
    doc_json = _glb_json(gencompile.compile(doc(body), "glb"))
    sided = {m["name"]: m.get("doubleSided", False) for m in doc_json["materials"]}
    assert sorted(sided.values()) == [False, True]


def test_glb_of_the_example_passes_the_validator(tmp_path):
    out = tmp_path / "t.glb"
    gencompile.compile_to_file(f"{ROOT}/examples/triangles.yaml", str(out), "glb")
    if shutil.which("node") is None:
        pytest.skip("node is installed by `make test`")
    r = subprocess.run(["node", f"{ROOT}/tools/validate-gltf.mjs", str(out)], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr


@needs_povray
def test_mesh2_in_csg_renders_like_hand_written_sdl(tmp_path):
    body = ("  - difference:\n      - mesh2:\n" + OCTAHEDRON.replace("      ", "          ")
            + "      - box: {corner1: [-2, 0.3, -2], corner2: [0, 2, 0]}\n"
            + "    material: {pigment: [0.9, 0.7, 0.2]}\n"
            + "  - triangle: {corner1: [-2, -1, 1], corner2: [2, -1, 1], corner3: [0, 1.5, 1.5]}\n"
            + "    material: {pigment: [0.3, 0.5, 0.9]}\n")
    text = ("camera: {location: [1, 2, -4], look_at: [0, 0, 0]}\n"
            "lights:\n  - {location: [4, 8, -6], color: White}\nobjects:\n") + body.split("objects:\n")[-1]
    ours = gencompile.compile(gencompile.load_string(text, "t.yaml"))
    theirs = """#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <1, 2, -4> right 1.33*x*(image_width/image_height)/(4/3) look_at <0, 0, 0> }
light_source { <4, 8, -6> color White }
difference {
  mesh2 {
    vertex_vectors { 6, <1,0,0>, <0,0,1>, <-1,0,0>, <0,0,-1>, <0,1,0>, <0,-1,0> }
    face_indices { 8, <4,1,0>, <4,2,1>, <4,3,2>, <4,0,3>, <5,0,1>, <5,1,2>, <5,2,3>, <5,3,0> }
    inside_vector <0, 0, 1>
  }
  box { <-2, 0.3, -2>, <0, 2, 0> }
  pigment { rgb <0.9, 0.7, 0.2> }
}
triangle { <-2, -1, 1>, <2, -1, 1>, <0, 1.5, 1.5> pigment { rgb <0.3, 0.5, 0.9> } }
"""
    value, ours_image, _ = sdl_psnr(ours, theirs, tmp_path)
    assert value >= 40
    assert float(ours_image.std()) > 10          # a picture, not a blank frame


OCTA_TRIANGLES = "".join(
    f"        - triangle: {{corner1: {a}, corner2: {b}, corner3: {c}}}\n" for a, b, c in [
        ("[1, 0, 0]", "[0, 0, 1]", "[0, 1, 0]"), ("[0, 0, 1]", "[-1, 0, 0]", "[0, 1, 0]"),
        ("[-1, 0, 0]", "[0, 0, -1]", "[0, 1, 0]"), ("[0, 0, -1]", "[1, 0, 0]", "[0, 1, 0]"),
        ("[1, 0, 0]", "[0, 0, -1]", "[0, -1, 0]"), ("[0, 0, -1]", "[-1, 0, 0]", "[0, -1, 0]"),
        ("[-1, 0, 0]", "[0, 0, 1]", "[0, -1, 0]"), ("[0, 0, 1]", "[1, 0, 0]", "[0, -1, 0]")])


def test_triangle_mesh_is_povrays_inline_mesh():
    sdl = gencompile.compile(doc("  - triangle_mesh:\n      triangles:\n" + OCTA_TRIANGLES
                                 + "    translate: [1, 0, 0]\n"))
    assert sdl.count("  triangle { ") == 8
    assert "mesh {\n  triangle { <1, 0, 0>, <0, 0, 1>, <0, 1, 0> }" in sdl
    assert "  inside_vector <0, 0, 1>\n  translate <1, 0, 0>\n}" in sdl
    fan = gencompile.compile(doc(
        "  - triangle_mesh:\n      triangles:\n        - repeat: {k: {from: 0, to: 2}}\n"
        "          smooth_triangle: {corner1: [k, 0, 0], normal1: z, corner2: [k + 1, 0, 0], "
        "normal2: z, corner3: [k, 1, 0], normal3: [0, 1, 1]}\n"))
    assert fan.count("smooth_triangle {") == 3 and "inside_vector" not in fan


def test_a_closed_triangle_mesh_is_a_solid_and_an_open_one_a_surface():
    m = trimesh.load(io.BytesIO(gencompile.compile(
        doc("  - triangle_mesh:\n      triangles:\n" + OCTA_TRIANGLES), "stl")), file_type="stl")
    assert m.is_watertight and m.volume == pytest.approx(4 / 3, rel=1e-6)
    opened = OCTA_TRIANGLES.split("\n", 1)[1]            # one face taken away
    result = gencompile.compile_result(doc("  - triangle_mesh:\n      triangles:\n" + opened
                                           + "  - box: {corner1: 0, corner2: 1}\n"), "stl")
    assert [w.message for w in result.warnings] == [
        "this triangle_mesh (its triangles do not close into a solid) is an open surface and "
        "has no solid to print; it is left out"]
    from gencompile.display import display_parts
    (part,) = display_parts(gencompile.build(
        doc("  - triangle_mesh:\n      triangles:\n" + opened))).parts
    assert part.double_sided and len(part.triangles) == 7


def test_viewers_show_the_triangles_of_a_definition():
    body = ("  - Fan:\n    material: Red\n    translate: [1, 0, 0]\n")
    text = ("camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\ndefine:\n  Fan:\n    union:\n"
            "      - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}\n"
            "      - triangle: {corner1: [0, 0, 0], corner2: [0, 1, 0], corner3: [-1, 0, 0]}\n"
            "objects:\n" + body)
    from gencompile.display import display_parts
    parts = display_parts(gencompile.build(gencompile.load_string(text, "t.yaml"))).parts
    assert len(parts) == 2 and all(p.double_sided for p in parts)
    placed = [p.vertices @ p.placements[0][:3, :3].T + p.placements[0][:3, 3] for p in parts]
    assert np.allclose(sorted(placed[0][:, 0]), [1, 1, 2])     # translated by the use
