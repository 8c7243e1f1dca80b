"""glTF as people see it: every example and thesis scene loaded with three.js's GLTFLoader
in headless Chromium (WebGL through SwiftShader, one browser session) and compared with
gencompile's own POV-Ray render of the same scene at the same size.

How the comparison is made, at 160x120:
* POV-Ray renders the scene's SDL with `+UA` (alpha output), leaving out its top-level
  infinite planes, which no mesh format holds; three.js renders the glb with the file's
  own camera and lights only, three.js's defaults otherwise (physical light units, sRGB
  output, no tone mapping: as POV-Ray 3.7 writes a linear scene to sRGB), on a
  transparent clear colour; POV-Ray's background is made see-through (transmit 1) for
  the alpha channel.
* Besides its lights, POV-Ray lights every surface with its ambient term: pigment x
  ambient x ambient_light, a uniform light. three.js gets the same as its environment:
  a uniform one of the radiance the file's `extras.ambient` gives (0.1 by default),
  which lights a white matte surface to 0.1 exactly and is what metals reflect (a PBR
  metal under point lights alone is black). Nothing else is added. (three.js's neutral
  RoomEnvironment, which model-viewer uses, is a bright studio: it lights a white matte
  surface to 1.5, fifteen times POV-Ray's ambient, and made features 1.67x and the
  radiosity room 1.62x as bright as POV-Ray, their walls clipped.)
* An object pixel is one whose alpha is above half. The silhouette IoU counts a pixel
  of one mask as matching when it lies within 2 pixels (a 5x5 dilation) of the other
  mask: |(A & dilate(B)) | (B & dilate(A))| / |A | B|; it must be at least 0.85.
* Object brightness is the mean of (R + G + B) / 3 over the pixels both masks hold;
  three.js's must be within a factor of 1.5 of POV-Ray's, or within 4 (of 255) of it
  for black objects, where a factor means nothing.
"""
import dataclasses
import json
import os
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image, ImageFilter

import gencompile
from gencompile import backends, ir
from gencompile.povray import render_sdl

from gencompile.result import Result

from conftest import EXAMPLES, ROOT, requires

WIDTH, HEIGHT = 160, 120

# Scenes whose POV-Ray picture a glTF cannot reproduce, with the reason. They are still
# loaded and rendered (no errors), but not compared.
NOT_COMPARABLE = {
    "fig22": "fisheye camera: glTF has only perspective cameras (written as a 150-degree one)",
    "fisheye": "fisheye camera: glTF has only perspective cameras (written as a 150-degree one)",
    "ground_fog": "ground fog: glTF has no participating media; the fog hides the scene's far half",
    "disc": "a disc is infinitely thin: it has no solid mesh, so mesh targets leave it out "
            "with a warning (POV-Ray draws it)",
    "finishes": "a sphere of glowing media (glTF has no media: the sphere that holds them "
                "is fully transparent there) and a refracting glass sphere: IoU 0.82",
    "sky_and_lights": "a sky_sphere, fog and a rainbow, which glTF has no place for: POV-Ray's "
                      "sky fills every background pixel (IoU 0.10)",
}

# Scenes with nothing a mesh target can hold (only discs and planes): their glb has the
# camera and lights and no mesh; it must still load without a message.
NO_MESHES = {
    "diffuse_back": "three discs over a plane: a disc has no solid mesh, a plane is infinite",
}

# Scenes whose silhouettes are compared but not their brightness, with the reason.
BRIGHTNESS_NOT_COMPARABLE = {
    "radiosity": "radiosity's bounce light, and a light that does not fade across a room "
                 "whose walls lie 1.4 to 4 units from it; a glTF point light falls off as "
                 "1/d^2 and nothing bounces: 0.45x",
}

BRIGHTNESS_FACTOR = 1.5

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
NODE_READY = shutil.which("node") is not None and all(
    os.path.isdir(os.path.join(ROOT, "node_modules", m)) for m in ("three", "playwright-core"))
pytestmark = [
    requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`"),
    requires(shutil.which("chromium") is None or not NODE_READY,
             "Chromium, three.js and playwright-core are installed by `make test`"),
]


def _stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def _as_meshes_hold_it(scene: ir.Scene) -> ir.Scene:
    """The scene without its top-level infinite planes, its background see-through
    (reflections still see its colour, the alpha channel does not)."""
    bg = scene.background
    if bg is not None:
        bg = dataclasses.replace(bg, filter=0.0, transmit=1.0)
    return dataclasses.replace(scene, background=bg, objects=[
        o for o in scene.objects if not isinstance(o, ir.Plane)])


def masks_and_rgb(png: str):
    img = np.asarray(Image.open(png).convert("RGBA"), dtype=np.float64)
    return img[..., 3] > 127, img[..., :3].mean(axis=2)


def dilate(mask: np.ndarray, pixels: int = 2) -> np.ndarray:
    img = Image.fromarray(mask.astype(np.uint8) * 255)
    return np.asarray(img.filter(ImageFilter.MaxFilter(2 * pixels + 1))) > 127


def silhouette_iou(a: np.ndarray, b: np.ndarray) -> float:
    """IoU of two masks, a pixel matching when within 2 pixels of the other mask."""
    union = a | b
    if not union.any():
        return 1.0
    return float(((a & dilate(b)) | (b & dilate(a))).sum() / union.sum())


def render_three(jobs: list, tmp) -> dict:
    """Render [(glb, png)] in one Chromium session; {glb: result line}."""
    job = tmp / "job.json"
    job.write_text(json.dumps({"width": WIDTH, "height": HEIGHT, "chromium": CHROMIUM,
                               "scenes": [{"glb": g, "png": p} for g, p in jobs]}))
    r = subprocess.run(["node", os.path.join(ROOT, "tests", "threejs", "render.mjs"), str(job)],
                       capture_output=True, text=True, cwd=ROOT, timeout=900)
    lines = [json.loads(ln) for ln in r.stdout.splitlines() if ln.startswith("{")]
    assert lines, r.stderr[-3000:]
    return {ln["glb"]: ln for ln in lines}


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("viewers")
    out, jobs = {}, []
    for ex in EXAMPLES:
        name = _stem(ex)
        path = os.path.join(ROOT, ex)
        glb = str(tmp / f"{name}.glb")
        gencompile.compile_to_file(path, glb, "glb")
        pov = str(tmp / f"{name}.pov.png")
        if name not in NOT_COMPARABLE:
            sdl = backends.emit("pov", _as_meshes_hold_it(gencompile.build(path)), {},
                                Result())     # lowered: a polyhedron is a mesh2
            render_sdl(sdl, pov, WIDTH, HEIGHT, "draft", extra_args=["+UA"])
        three = str(tmp / f"{name}.three.png")
        jobs.append((glb, three))
        out[name] = {"glb": glb, "pov": pov, "three": three}
    results = render_three(jobs, tmp)
    for v in out.values():
        v["result"] = results.get(v["glb"])
    return out


@pytest.mark.parametrize("name", [_stem(e) for e in EXAMPLES])
def test_three_js_shows_what_povray_shows(renders, name):
    r = renders[name]
    result = r["result"]
    assert result is not None and "error" not in result, result
    assert result["messages"] == [], result["messages"]        # GLTFLoader said nothing
    info = result["info"]   # every mesh has normals, or none and is shaded flat
    assert (info["meshes"] > 0 or name in NO_MESHES) and \
        info["normals"] + info["flat"] == info["meshes"], info
    if name in NOT_COMPARABLE or name in NO_MESHES:
        return
    pov_mask, pov_rgb = masks_and_rgb(r["pov"])
    three_mask, three_rgb = masks_and_rgb(r["three"])
    iou = silhouette_iou(pov_mask, three_mask)
    both = pov_mask & three_mask
    pov_mean = float(pov_rgb[both].mean()) if both.any() else 0.0
    three_mean = float(three_rgb[both].mean()) if both.any() else 0.0
    ratio = three_mean / pov_mean if pov_mean > 0 else float("inf")
    print(f"{name}: IoU {iou:.3f}, brightness POV-Ray {pov_mean:.1f}, three.js {three_mean:.1f}"
          + (f" ({ratio:.2f}x)" if pov_mean > 0 else ""))
    assert iou >= 0.85, f"{name}: silhouette IoU {iou:.3f}"
    if name in BRIGHTNESS_NOT_COMPARABLE:
        return
    f = BRIGHTNESS_FACTOR
    assert pov_mean / f <= three_mean <= pov_mean * f or abs(three_mean - pov_mean) <= 4, \
        f"{name}: object brightness {three_mean:.1f} in three.js, {pov_mean:.1f} in POV-Ray: " \
        f"{ratio:.2f}x (at most {f}x either way)"
