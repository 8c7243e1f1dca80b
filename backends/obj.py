"""Wavefront OBJ with its MTL: one `o` group per mesh, materials carried across.

Right-handed and y up (the OBJ convention), so z is negated from POV-Ray's frame.
Instance sets are written out instance by instance (OBJ has no instancing), named
`name[k]`; a colour that varies per instance goes on its vertices (`v x y z r g b`).
Vertex normals (`vn`) are smooth on curved surfaces and split along sharp edges. An
image_map glTF shows as a texture is one here too: `vt` by the same projection and
`map_Kd` of a copy of its PNG beside the OBJ.
"""
from __future__ import annotations

import numpy as np

from gencompile.display import texture_image
from gencompile.mesh import to_frame
from gencompile.pbr import pbr

from gencompile.text import obj_comment, obj_token, source_name

from . import _meshio
from .gltf_textures import image_uvs, white

NAME = "obj"
EXTENSIONS = (".obj", ".mtl")
DESCRIPTION = "Wavefront OBJ with an MTL file of materials (y up)"
SUPPORTS = _meshio.SUPPORTS


def emit(scene, options: dict | None = None, result=None) -> dict:
    """{'<stem>.obj': bytes, '<stem>.mtl': bytes}; the caller names the stem."""
    options = {} if options is None else options
    stem = options.get("stem", "scene")
    if obj_token(stem) != stem:
        from gencompile.diagnostics import BackendError
        raise BackendError(f"the OBJ names its MTL file in an 'mtllib' line, which cannot hold "
                           f"'{stem}.mtl': choose an output file name without spaces, '#' or "
                           "control characters")
    parts = _meshio.parts(scene, options, _meshio.result_of(result),
                          instanced=False, textures=True)   # instances written out
    materials: dict = {}
    images: dict = {}   # image path -> its file name beside the OBJ
    obj = [f"# gencompile from {obj_comment(source_name(scene.source_file))}\n",
           f"mtllib {obj_token(stem)}.mtl\n"]
    base = base_vt = 1
    for p in parts:
        textured = p.texture_frame is not None
        key = (id(p.material), textured)
        if key not in materials:
            materials[key] = (_unique(obj_token(_meshio.material_name(p.material, len(materials))),
                                      [n for n, _ in materials.values()]), p.material)
            if textured:
                _image_file(texture_image(p.material).path, stem, images)
        mname = materials[key][0]
        placements = p.placements if p.placements is not None else np.eye(4)[None]
        vertices, triangles, normals, uv = p.vertices, p.triangles, p.normals, None
        if textured:   # POV-Ray's projection, as in glTF; OBJ's v runs up
            vertices, triangles, normals, uv = image_uvs(
                vertices, triangles, normals, p.texture_frame, texture_image(p.material).map_type)
            uv = np.stack([uv[:, 0], 1 - uv[:, 1]], axis=1)
        for k, m in enumerate(placements):
            v = vertices @ m[:3, :3].T + m[:3, 3]
            n = normals @ np.linalg.inv(m[:3, :3])      # normals: the inverse transpose
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
            f = triangles
            if np.linalg.det(m[:3, :3]) < 0:
                f = f[:, ::-1]
            v, f = to_frame(v, f, "gltf", options.get("scale", 1.0))
            n = to_frame(n, f, "gltf")[0]
            name = p.name if len(placements) == 1 else f"{p.name}[{k}]"
            obj.append(f"o {obj_token(name)}\nusemtl {mname}\n")
            if p.instance_colors is not None:   # the common `v x y z r g b` extension
                rgb = np.broadcast_to(p.instance_colors[k], v.shape)
                obj.append(_meshio.rows("v %.9g %.9g %.9g %.6g %.6g %.6g\n", np.hstack([v, rgb])))
            else:
                obj.append(_meshio.rows("v %.9g %.9g %.9g\n", v))
            obj.append(_meshio.rows("vn %.6g %.6g %.6g\n", n))
            if uv is not None:
                obj.append(_meshio.rows("vt %.7g %.7g\n", uv))
                corners = np.stack([f + base, f + base_vt, f + base], axis=2).reshape(-1, 9)
                obj.append(_meshio.rows("f %d/%d/%d %d/%d/%d %d/%d/%d\n", corners))
                base_vt += len(uv)
            else:
                obj.append(_meshio.rows("f %d//%d %d//%d %d//%d\n",
                                        np.repeat(f + base, 2, axis=1)))
            base += len(v)
    mtl = [f"# gencompile from {obj_comment(source_name(scene.source_file))}\n"]
    for (_, textured), (name, m) in materials.items():
        q = pbr(white(m) if textured else m, scene.default_finish)
        r, g, b, a = q.base_color
        ks = (0.04 + 0.96 * q.metallic) * (q.specular > 0)
        ns = 2.0 / max(q.roughness ** 4, 1e-4) - 2.0
        mtl.append(f"\nnewmtl {name}\nKa 0 0 0\nKd {r:.6g} {g:.6g} {b:.6g}\n"
                   f"Ks {ks:.6g} {ks:.6g} {ks:.6g}\nNs {min(ns, 1000):.6g}\n"
                   f"Ke {q.emissive[0]:.6g} {q.emissive[1]:.6g} {q.emissive[2]:.6g}\n"
                   f"d {a:.6g}\nillum 2\nPm {q.metallic:.6g}\nPr {q.roughness:.6g}\n")
        if textured:   # the image's colours times Kd (white), or Ke where self-lit
            image = images[texture_image(m).path][0]
            mtl.append(f"map_Kd {image}\n" + (f"map_Ke {image}\n" if any(q.emissive) else ""))
    out = {f"{stem}.obj": "".join(obj).encode(), f"{stem}.mtl": "".join(mtl).encode()}
    out.update(images.values())
    return out


def _image_file(path: str, stem: str, images: dict) -> None:
    """Give image `path` its file beside the OBJ, `<stem>_<k>_<name>.png`, read once."""
    if path not in images:
        import os
        name = obj_token(f"{stem}_{len(images)}_{os.path.basename(path)}")
        with open(path, "rb") as fh:
            images[path] = (name, fh.read())


def _unique(name: str, taken: list) -> str:
    out, k = name, 2
    while out in taken:
        out, k = f"{name}_{k}", k + 1
    return out
