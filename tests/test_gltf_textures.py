"""image_map pigments as glTF textures: TEXCOORD_0 by POV-Ray's planar, spherical and
cylindrical projections, the PNG embedded, three.js showing the picture where POV-Ray
does; other map types keep the mean colour and the warning. OBJ: `vt` and `map_Kd`."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image

import gencompile
from gencompile import backends
from gencompile.povray import render_sdl
from gencompile.result import Result

from conftest import ROOT, requires
from test_viewer_output import accessor, glb_parts

# 4 x 2 pixels of 8 colours: a flipped or shifted projection shows other colours
COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0),
           (255, 0, 255), (0, 255, 255), (255, 255, 255), (40, 40, 40)]

SCENE = """camera: {location: [0, 0, -6], look_at: [0, 0, 0]}
lights:
  - {location: [-10, 20, -30], color: White}
objects:
  - box: {corner1: [-2.5, -1, 0], corner2: [-0.5, 1, 1]}
    material: {pigment: {image_map: {file: tex.png, interpolate: 2}, scale: 2,
                         translate: [-2.5, -1, 0]}}
  - sphere: {radius: 0.9, center: [0, 0, 0]}
    translate: [1.2, 0.9, 0]
    material: {pigment: {image_map: {file: tex.png, map_type: spherical}, rotate: [0, 30, 0]},
               finish: {ambient: 1, diffuse: 0}}
  - cylinder: {base: [0, 0, 0], cap: [0, 1, 0], radius: 0.7}
    translate: [1.2, -1.6, 0]
    material: {pigment: {image_map: {file: tex.png, map_type: cylindrical}, rotate: [0, -20, 0]}}
"""


@pytest.fixture
def scene(tmp_path):
    im = Image.new("RGB", (4, 2))
    for k, c in enumerate(COLOURS):
        im.putpixel((k % 4, k // 4), c)
    im.save(tmp_path / "tex.png")
    path = tmp_path / "s.yaml"
    path.write_text(SCENE)
    return path


def test_image_maps_become_textures_with_their_projections(scene, tmp_path):
    r = gencompile.compile_result(str(scene), "glb")
    assert not any("image_map" in w.message for w in r.warnings)
    doc, blob = glb_parts(r.output)
    (image,) = doc["images"]
    view = doc["bufferViews"][image["bufferView"]]
    png = blob[view["byteOffset"]:view["byteOffset"] + view["byteLength"]]
    assert png == (tmp_path / "tex.png").read_bytes()              # embedded as it is
    assert [s["magFilter"] for s in doc["samplers"]] == [9729, 9728]   # interpolate 2; none
    box, sphere, _ = doc["meshes"]
    material = doc["materials"][box["primitives"][0]["material"]]
    assert material["pbrMetallicRoughness"]["baseColorTexture"] == {"index": 0}
    assert material["pbrMetallicRoughness"]["baseColorFactor"][:3] == [1, 1, 1]
    glowing = doc["materials"][sphere["primitives"][0]["material"]]
    assert glowing["emissiveTexture"] == {"index": 1}             # ambient 1: self-lit
    # planar: (x, y) in the image's space, which is scale 2 then translate (-2.5, -1)
    (prim,) = box["primitives"]
    p = accessor(doc, blob, prim["attributes"]["POSITION"])
    uv = accessor_vec2(doc, blob, prim["attributes"]["TEXCOORD_0"])
    assert np.allclose(uv[:, 0], (p[:, 0] + 2.5) / 2, atol=1e-6)
    assert np.allclose(uv[:, 1], 1 - (p[:, 1] + 1) / 2, atol=1e-6)  # glTF's t runs down
    # spherical: no triangle crosses the seam the long way round
    for prim in sphere["primitives"]:
        uv = accessor_vec2(doc, blob, prim["attributes"]["TEXCOORD_0"])
        tri = accessor(doc, blob, prim["indices"]).reshape(-1, 3)
        assert np.ptp(uv[tri][..., 0], axis=1).max() < 0.5


def accessor_vec2(doc, blob, index) -> np.ndarray:
    a = doc["accessors"][index]
    assert (a["type"], a["componentType"]) == ("VEC2", 5126)
    view = doc["bufferViews"][a["bufferView"]]
    return np.frombuffer(blob, np.float32, a["count"] * 2, view["byteOffset"]).reshape(-1, 2)


@pytest.mark.parametrize("pigment", ["{image_map: {file: tex.png, map_type: torus}}",
                                     "{image_map: {file: tex.png, once: true}}"])
def test_other_image_maps_keep_the_mean_colour_with_the_warning(scene, pigment):
    scene.write_text("objects:\n  - sphere: {radius: 1}\n    material: {pigment: "
                     + pigment + "}\n")
    r = gencompile.compile_result(str(scene), "glb")
    assert any("image_map" in w.message for w in r.warnings)
    doc, _ = glb_parts(r.output)
    assert "textures" not in doc and "TEXCOORD_0" not in doc["meshes"][0]["primitives"][0][
        "attributes"]


def test_instances_of_one_image_frame_share_a_mesh_and_others_get_their_own(scene):
    # moved by their own transforms, the image moves with them: one shared geometry;
    # spheres of their own centres see the image around the origin: one mesh each
    text = ("objects:\n  - repeat: {i: {from: 0, to: 2}}\n    sphere: {radius: 0.4}\n"
            "    translate: [i, 0, 0]\n    material: {pigment: {image_map: {file: tex.png, "
            "map_type: spherical}}}\n"
            "  - repeat: {i: {from: 0, to: 2}}\n    sphere: {center: [i, 2, 0], radius: 0.4}\n"
            "    material: {pigment: {image_map: {file: tex.png, map_type: spherical}}}\n")
    scene.write_text(text)
    doc, blob = glb_parts(gencompile.compile(str(scene), "glb"))
    moved = [doc["nodes"][k] for k in doc["nodes"][0]["children"]]
    assert len({n["mesh"] for n in moved}) == 1
    own = [n for n in doc["nodes"] if n["name"].startswith("object1[")]
    assert len({n["mesh"] for n in own}) == 3
    # the image's space is the scene's (a sphere's centre is no transform): sphere 1 at
    # (1, 2, 0) has u = the angle about y of its points seen from the origin
    node = own[1]
    attrs = doc["meshes"][node["mesh"]]["primitives"][0]["attributes"]
    p = accessor(doc, blob, attrs["POSITION"]) + node.get("translation", [0, 0, 0])
    u = accessor_vec2(doc, blob, attrs["TEXCOORD_0"])[:, 0]
    expected = np.mod(np.arctan2(-p[:, 2], p[:, 0]), 2 * np.pi) / (2 * np.pi)  # POV-Ray's z
    turn = np.abs(u - expected) % 1
    assert np.minimum(turn, 1 - turn).max() < 1e-5


VALIDATOR = os.path.join(ROOT, "tools", "validate-gltf.mjs")


@requires(shutil.which("node") is None or
          not os.path.isdir(os.path.join(ROOT, "node_modules", "gltf-validator")),
          "the glTF-Validator is installed by `make test`")
def test_textured_glb_and_gltf_validate(scene, tmp_path):
    paths = [str(tmp_path / "s.glb"), str(tmp_path / "s.gltf")]
    for p in paths:
        gencompile.compile_to_file(str(scene), p, os.path.splitext(p)[1][1:])
    r = subprocess.run(["node", VALIDATOR, *paths], capture_output=True, text=True, cwd=ROOT,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    for report in json.loads(r.stdout):
        issues = report["issues"]
        assert (issues["numErrors"], issues["numWarnings"]) == (0, 0), issues["messages"][:5]
    assert json.loads(open(paths[1]).read())["images"][0]["mimeType"] == "image/png"


def _viewers_ready() -> bool:
    return shutil.which("povray") is not None and shutil.which("chromium") is not None and \
        all(os.path.isdir(os.path.join(ROOT, "node_modules", m))
            for m in ("three", "playwright-core"))


@requires(not _viewers_ready(), "POV-Ray, Chromium, three.js and playwright-core are "
          "installed by `make test`")
def test_three_js_shows_the_image_where_povray_does(scene, tmp_path):
    from test_viewers import HEIGHT, WIDTH, _as_meshes_hold_it, masks_and_rgb, render_three
    from test_viewers import silhouette_iou
    glb, three, pov = (str(tmp_path / n) for n in ("s.glb", "three.png", "pov.png"))
    gencompile.compile_to_file(str(scene), glb, "glb")
    sdl = backends.emit("pov", _as_meshes_hold_it(gencompile.build(str(scene))), {}, Result())
    render_sdl(sdl, pov, WIDTH, HEIGHT, "draft", extra_args=["+UA"])
    result = render_three([(glb, three)], tmp_path)[glb]
    assert "error" not in result and result["messages"] == [], result
    pov_mask, _ = masks_and_rgb(pov)
    three_mask, _ = masks_and_rgb(three)
    assert silhouette_iou(pov_mask, three_mask) >= 0.95
    a = np.asarray(Image.open(pov).convert("RGB"), dtype=float)
    b = np.asarray(Image.open(three).convert("RGB"), dtype=float)
    both = pov_mask & three_mask
    diff = np.abs(a - b).max(axis=2)[both]
    # the image's colours where POV-Ray has them (the mean colour instead: 117 and 76%)
    assert diff.mean() < 12 and (diff > 48).mean() < 0.05, (diff.mean(), (diff > 48).mean())


def test_obj_has_texture_coordinates_and_the_image_beside_it(scene, tmp_path):
    out = tmp_path / "o" / "s.obj"
    out.parent.mkdir()
    r = gencompile.compile_to_file(str(scene), str(out), "obj")
    assert not any("image_map" in w.message for w in r.warnings)
    mtl = (tmp_path / "o" / "s.mtl").read_text()
    (image,) = set(line.split()[1] for line in mtl.splitlines() if line.startswith("map_Kd"))
    assert (tmp_path / "o" / image).read_bytes() == (tmp_path / "tex.png").read_bytes()
    assert "map_Ke" in mtl                                   # the self-lit sphere
    import trimesh
    meshes = trimesh.load(str(out), process=False, group_material=False)
    box = min(meshes.geometry.values(), key=lambda g: g.bounds[0][0])   # the leftmost
    assert box.visual.kind == "texture"
    v, uv = np.asarray(box.vertices), np.asarray(box.visual.uv)
    assert np.allclose(uv[:, 0], (v[:, 0] + 2.5) / 2, atol=1e-6)   # planar, as in glTF
    assert np.allclose(uv[:, 1], (v[:, 1] + 1) / 2, atol=1e-6)     # OBJ's v runs up
