"""image_map pigments as glTF textures (README: "Looks in glTF").

A part whose pigment is a planar, spherical or cylindrical image_map
(gencompile.display.texture_image) gets TEXCOORD_0 computed from its vertices in the
image's own space, by POV-Ray's own projections (its imageutil.cpp):

* planar: u = x, v = y (the image's lower-left corner at the origin, one image per unit);
* cylindrical: u = the angle about y from +x towards +z / 360 degrees, v = y;
* spherical: u as cylindrical, v = 1/2 + asin(y / |p|) / 180 degrees;

and glTF's t = 1 - v (its images run top to bottom). Triangles that straddle the seam
(u = 0 = 1) get copies of their vertices on the far side of it, and a vertex on the axis
(a pole), where u means nothing, takes its triangle's other corners' mean u. The PNG is
embedded in the buffer as it is (so as in the .gltf's data URI); the sampler repeats it,
nearest-pixel as POV-Ray without `interpolate`, bilinear with it.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from PIL import Image

from gencompile import ir
from gencompile.display import texture_image

_NEAREST, _LINEAR, _LINEAR_MIPMAP_LINEAR = 9728, 9729, 9987
_REPEAT = 10497


def image_uvs(vertices, triangles, normals, frame, map_type: str):
    """(vertices, triangles, normals, (V, 2) texture coordinates) of a mesh whose
    vertices `frame` (4, 4) takes into the image's space; vertices are copied where a
    triangle needs another u at the seam or a pole."""
    p = vertices @ frame[:3, :3].T + frame[:3, 3]
    corners = p[triangles]                                      # (T, 3, 3)
    x, y, z = corners[..., 0], corners[..., 1], corners[..., 2]
    if map_type == "planar":
        u, v = x, y
        pole = np.zeros_like(x, dtype=bool)
    else:
        radial = np.hypot(x, z)
        u = np.mod(np.arctan2(z, x), 2 * np.pi) / (2 * np.pi)
        scale = np.max(np.abs(p)) if len(p) else 1.0
        pole = radial <= 1e-9 * max(scale, 1e-300)
        if map_type == "cylindrical":
            v = y
        else:
            v = 0.5 + np.arcsin(np.clip(y / np.maximum(np.hypot(radial, y), 1e-300), -1, 1)) \
                / np.pi
        low = np.where(pole, np.inf, u).min(axis=1)
        high = np.where(pole, -np.inf, u).max(axis=1)
        across = (high - low) > 0.5                             # straddles the seam
        u = np.where(across[:, None] & (u < 0.5), u + 1, u)
        if pole.any():
            known = (~pole).sum(axis=1)
            mean = np.where(pole, 0, u).sum(axis=1) / np.maximum(known, 1)
            u = np.where(pole, mean[:, None], u)
    uv = np.stack([u, 1 - v], axis=-1).reshape(-1, 2)
    rows = np.hstack([triangles.reshape(-1, 1).astype(float), uv])
    uniq, inverse = np.unique(rows, axis=0, return_inverse=True)
    source = uniq[:, 0].astype(np.int64)
    return (vertices[source], inverse.reshape(-1, 3), normals[source], uniq[:, 1:])


class Textures:
    """The images, samplers and textures of one document."""

    def __init__(self, doc: dict, buf):
        self.doc, self.buf = doc, buf
        self._images: dict = {}
        self._textures: dict = {}

    def texture(self, material) -> int | None:
        """The texture index of a material's image_map (None when it has none a viewer
        shows), adding the image, its sampler and the texture at their first use."""
        im = texture_image(material)
        if im is None:
            return None
        key = (im.path, im.interpolate)
        if key not in self._textures:
            doc = self.doc
            sampler = {"magFilter": _NEAREST, "minFilter": _NEAREST,
                       "wrapS": _REPEAT, "wrapT": _REPEAT} if im.interpolate is None else \
                {"magFilter": _LINEAR, "minFilter": _LINEAR_MIPMAP_LINEAR,
                 "wrapS": _REPEAT, "wrapT": _REPEAT}
            doc.setdefault("samplers", [])
            if sampler not in doc["samplers"]:
                doc["samplers"].append(sampler)
            doc.setdefault("textures", []).append(
                {"sampler": doc["samplers"].index(sampler), "source": self._image(im.path)})
            self._textures[key] = len(doc["textures"]) - 1
        return self._textures[key]

    def _image(self, path: str) -> int:
        if path not in self._images:
            with open(path, "rb") as fh:
                data = fh.read()
            view = self.buf.add_bytes(data)
            self.doc.setdefault("images", []).append({"bufferView": view,
                                                      "mimeType": "image/png"})
            self._images[path] = len(self.doc["images"]) - 1
        return self._images[path]


def white(m: ir.Material) -> ir.Material:
    """Material `m` with a white pigment of the same filter and transmit (the factor a
    texture's colours are multiplied by)."""
    c = m.pigment.color
    return replace(m, pigment=replace(m.pigment, color=replace(c, rgb=np.ones(3))))


def material_texture(entry: dict, texture: int, q, path: str) -> None:
    """Give glTF material `entry` (of PBR values `q`, its pigment white) its image:
    the base colour's texture, and the emissive one where the material glows."""
    entry["pbrMetallicRoughness"]["baseColorTexture"] = {"index": texture}
    if any(q.emissive):
        entry["emissiveTexture"] = {"index": texture}
    if has_alpha(path):
        entry["alphaMode"] = "BLEND"


def has_alpha(path: str) -> bool:
    """Whether a PNG has pixels that are not opaque (POV-Ray's image_map: transmit)."""
    with Image.open(path) as im:
        if im.mode not in ("RGBA", "LA", "PA") and "transparency" not in im.info:
            return False
        return im.convert("RGBA").getextrema()[3][0] < 255
