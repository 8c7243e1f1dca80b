"""glTF 2.0, as .gltf (JSON with an embedded buffer) or .glb (binary).

Right-handed and y up: POV-Ray's z is negated and triangle winding reversed, so faces
stay outward. An instance set is one mesh shared by one node per instance. Materials
map to PBR by the table in gencompile.pbr; the camera becomes a perspective camera with
the same vertical field of view; lights use KHR_lights_punctual.
"""
from __future__ import annotations

import base64
import json
import math
import struct

import numpy as np

from gencompile import ir
from gencompile.mesh import matrix_to_frame, node_matrix, to_frame
from gencompile.pbr import pbr
from gencompile.text import source_name

from . import _meshio

NAME = "glb"
EXTENSIONS = (".glb",)
DESCRIPTION = "glTF 2.0 binary (y up, PBR materials, camera, KHR_lights_punctual)"

# Instance sets at least this large use EXT_mesh_gpu_instancing (one node, binary
# per-instance TRS); smaller ones get one node per instance, which every viewer reads.
GPU_INSTANCING_MIN = 100_000

_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_FLOAT, _UINT32 = 5126, 5125


def emit(scene, options: dict | None = None) -> bytes:
    """The scene as a .glb."""
    doc, blob = build(scene, {} if options is None else options)
    return glb_bytes(doc, blob)


def emit_gltf(scene, options: dict | None = None) -> bytes:
    """The scene as a .gltf with its buffer embedded as a data URI."""
    doc, blob = build(scene, {} if options is None else options)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + \
        base64.b64encode(blob).decode("ascii")
    return (json.dumps(doc, indent=1, sort_keys=False) + "\n").encode()


def glb_bytes(doc: dict, blob: bytes) -> bytes:
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<II", len(js), 0x4E4F534A)
            + js + struct.pack("<II", len(blob), 0x004E4942) + blob)


class _Buffer:
    def __init__(self):
        self.chunks: list = []
        self.size = 0
        self.views: list = []
        self.accessors: list = []

    def add(self, array: np.ndarray, target: int, kind: str, ctype: int, minmax=False) -> int:
        data = np.ascontiguousarray(array).tobytes()
        pad = -self.size % 4
        if pad:
            self.chunks.append(b"\0" * pad)
            self.size += pad
        self.views.append({"buffer": 0, "byteOffset": self.size, "byteLength": len(data),
                           "target": target})
        self.chunks.append(data)
        self.size += len(data)
        acc = {"bufferView": len(self.views) - 1, "componentType": ctype,
               "count": int(array.shape[0] if kind != "SCALAR" else array.size), "type": kind}
        if minmax:
            acc["min"] = [float(x) for x in array.min(axis=0)]
            acc["max"] = [float(x) for x in array.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1


def _node_transform(node: dict, m: np.ndarray) -> bool:
    """Put 4x4 `m` on a glTF node as TRS; False when it is not decomposable."""
    if np.allclose(m, np.eye(4)):
        return True
    t, q, s, ok = (a[0] for a in _trs_batch(m[None]))
    if not ok:
        return False
    if not np.allclose(t, 0):
        node["translation"] = [float(x) for x in t]
    if not np.allclose(q, [0, 0, 0, 1]):
        node["rotation"] = [float(x) for x in q]
    if not np.allclose(s, 1):
        node["scale"] = [float(x) for x in s]
    return True


def _trs_batch(mats: np.ndarray):
    """(translations, quaternions xyzw, scales, decomposable mask) of (N, 4, 4) matrices;
    a matrix that shears is not decomposable."""
    t = mats[:, :3, 3]
    a = mats[:, :3, :3]
    s = np.linalg.norm(a, axis=1)                      # column norms, (N, 3)
    ok = np.all(s > 1e-12, axis=1)
    r = a / np.where(s > 1e-12, s, 1)[:, None, :]
    flip = np.linalg.det(r) < 0
    s[flip, 0] *= -1
    r[flip, :, 0] *= -1
    ok &= np.all(np.abs(np.einsum("nji,njk->nik", r, r) - np.eye(3)) < 1e-6, axis=(1, 2))
    w = np.sqrt(np.maximum(0, 1 + r[:, 0, 0] + r[:, 1, 1] + r[:, 2, 2])) / 2
    x = np.copysign(np.sqrt(np.maximum(0, 1 + r[:, 0, 0] - r[:, 1, 1] - r[:, 2, 2])) / 2,
                    r[:, 2, 1] - r[:, 1, 2])
    y = np.copysign(np.sqrt(np.maximum(0, 1 - r[:, 0, 0] + r[:, 1, 1] - r[:, 2, 2])) / 2,
                    r[:, 0, 2] - r[:, 2, 0])
    z = np.copysign(np.sqrt(np.maximum(0, 1 - r[:, 0, 0] - r[:, 1, 1] + r[:, 2, 2])) / 2,
                    r[:, 1, 0] - r[:, 0, 1])
    q = np.stack([x, y, z, w], axis=1)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return t, q, s, ok


def _instance_nodes(name, mesh_index, t, q, s, ok) -> list:
    """One glTF node per instance, with only the TRS parts that differ from identity."""
    has_t = ~np.all(np.abs(t) < 1e-12, axis=1)
    has_q = ~np.all(np.abs(q - [0, 0, 0, 1]) < 1e-9, axis=1)
    has_s = ~np.all(np.abs(s - 1) < 1e-9, axis=1)
    tl, ql, sl = t.tolist(), q.tolist(), s.tolist()
    nodes = []
    for k in range(len(t)):
        node = {"name": f"{name}[{k}]"}
        if ok[k]:
            node["mesh"] = mesh_index
            if has_t[k]:
                node["translation"] = tl[k]
            if has_q[k]:
                node["rotation"] = ql[k]
            if has_s[k]:
                node["scale"] = sl[k]
        nodes.append(node)
    return nodes


def _look_at(eye, target, up):
    """A camera-to-world rotation (right-handed): -z looks at target, +y towards up."""
    f = target - eye
    f = f / np.linalg.norm(f)
    x = np.cross(f, up)
    if np.linalg.norm(x) < 1e-9:
        x = np.cross(f, [1.0, 0, 0]) if abs(f[0]) < 0.9 else np.cross(f, [0, 0, 1.0])
    x = x / np.linalg.norm(x)
    y = np.cross(x, f)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, -f, eye
    return m


def build(scene: ir.Scene, options: dict):
    """(glTF JSON document, binary buffer)."""
    scale = float(options.get("scale", 1.0))
    warnings = options.setdefault("warnings", [])
    parts = _meshio.parts(scene, options)
    buf = _Buffer()
    doc: dict = {"asset": {"version": "2.0", "generator": "gencompile"},
                 "scene": 0, "scenes": [{"name": source_name(scene.source_file), "nodes": []}],
                 "nodes": [], "meshes": [], "materials": []}
    roots = doc["scenes"][0]["nodes"]
    mat_index: dict = {}
    extensions: set = set()

    def material(m):
        q = pbr(m, scene.default_finish)
        name = _meshio.material_name(m, len(mat_index))
        key = (name, q)
        if key not in mat_index:
            entry = {"name": name, "pbrMetallicRoughness": {
                "baseColorFactor": [round(x, 6) for x in q.base_color],
                "metallicFactor": round(q.metallic, 6), "roughnessFactor": round(q.roughness, 6)}}
            if any(q.emissive):
                entry["emissiveFactor"] = [round(x, 6) for x in q.emissive]
            if q.base_color[3] < 1:
                entry["alphaMode"] = "BLEND"
            mat_index[key] = len(doc["materials"])
            doc["materials"].append(entry)
        return mat_index[key]

    def mesh(name, v, f, mat, colors=None):
        attrs = {"POSITION": buf.add(v.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT,
                                     minmax=True)}
        if colors is not None:
            attrs["COLOR_0"] = buf.add(colors.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT)
        idx = buf.add(f.astype(np.uint32).ravel(), _ELEMENT_ARRAY_BUFFER, "SCALAR", _UINT32)
        doc["meshes"].append({"name": name, "primitives": [
            {"attributes": attrs, "indices": idx, "material": material(mat)}]})
        return len(doc["meshes"]) - 1

    for p in parts:
        v, f = to_frame(p.vertices, p.triangles, "gltf", scale)
        if p.placements is None:
            roots.append(len(doc["nodes"]))
            doc["nodes"].append({"name": p.name, "mesh": mesh(p.name, v, f, p.material, p.colors)})
            continue
        mats = matrix_to_frame(p.placements, "gltf")
        mats[:, :3, 3] *= scale
        t, q, sc, ok = _trs_batch(mats)
        if len(mats) >= options.get("gpu_instancing_min", GPU_INSTANCING_MIN) and ok.all():
            # One node, per-instance TRS in the binary buffer: EXT_mesh_gpu_instancing.
            attrs = {"TRANSLATION": buf.add(t.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT),
                     "ROTATION": buf.add(q.astype(np.float32), _ARRAY_BUFFER, "VEC4", _FLOAT),
                     "SCALE": buf.add(sc.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT)}
            for a in attrs.values():
                buf.views[buf.accessors[a]["bufferView"]].pop("target")
            roots.append(len(doc["nodes"]))
            doc["nodes"].append({"name": p.name, "mesh": mesh(p.name, v, f, p.material),
                                 "extensions": {"EXT_mesh_gpu_instancing": {"attributes": attrs}}})
            extensions.add("EXT_mesh_gpu_instancing")
            continue
        parent = {"name": p.name, "children": []}
        roots.append(len(doc["nodes"]))
        doc["nodes"].append(parent)
        shared = mesh(p.name, v, f, p.material) if ok.any() else None
        first = len(doc["nodes"])
        doc["nodes"].extend(_instance_nodes(p.name, shared, t, q, sc, ok))
        parent["children"] = list(range(first, len(doc["nodes"])))
        for k in np.nonzero(~ok)[0]:   # a shear: bake it into this instance's vertices
            m = mats[k]
            vv = v @ m[:3, :3].T + m[:3, 3]
            ff = f[:, ::-1] if np.linalg.det(m[:3, :3]) < 0 else f
            node = doc["nodes"][first + int(k)]
            node["mesh"] = mesh(node["name"], vv, ff, p.material)

    _camera(scene, doc, roots, scale, warnings)
    _lights(scene, doc, roots, scale, extensions)
    if extensions:
        doc["extensionsUsed"] = sorted(extensions)
    if "EXT_mesh_gpu_instancing" in extensions:   # without it, a viewer shows one instance
        doc["extensionsRequired"] = ["EXT_mesh_gpu_instancing"]
    if not doc["meshes"]:
        for k in ("meshes", "materials"):
            doc.pop(k)
    doc["buffers"] = [{"byteLength": buf.size}]
    doc["bufferViews"] = buf.views
    doc["accessors"] = buf.accessors
    if not buf.views:
        for k in ("buffers", "bufferViews", "accessors"):
            doc.pop(k)
    return doc, b"".join(buf.chunks)


def _camera(scene, doc, roots, scale, warnings):
    from gencompile.diagnostics import Warning_

    c = scene.camera
    up = c.sky if c.sky is not None else (c.up if c.up is not None else np.array([0.0, 1, 0]))
    # Without `right`, the SDL fits the image's aspect ratio (POV-Ray's 1.33 at 4:3), so
    # the glTF camera leaves aspectRatio to the viewport; an `angle` (POV-Ray's
    # horizontal view) is turned into yfov at the default 640x480.
    up_len = float(np.linalg.norm(c.up)) if c.up is not None else 1.0
    right_len = float(np.linalg.norm(c.right)) if c.right is not None else 1.33 * up_len
    aspect = right_len / up_len
    if c.kind == "fisheye":
        hfov = min(c.angle if c.angle is not None else 180.0, 150.0)
        warnings.append(Warning_(f"glTF has no fisheye camera: written as the nearest "
                                 f"perspective camera ({hfov:g} degrees across)", c.span))
    elif c.angle is not None:
        hfov = c.angle
    else:
        hfov = math.degrees(2 * math.atan(right_len / 2))   # POV-Ray's direction length 1
    if c.kind == "orthographic":
        warnings.append(Warning_("the orthographic camera is written as a perspective one",
                                 c.span))
    yfov = 2 * math.atan(math.tan(math.radians(hfov) / 2) / aspect)
    s = np.diag([1.0, 1.0, -1.0])
    world = _look_at(s @ c.location * scale, s @ c.look_at * scale, s @ up)
    post = matrix_to_frame(ir.compose(c.transforms), "gltf")
    post[:3, 3] *= scale
    node = {"name": "camera", "camera": 0}
    _node_transform(node, post @ world)
    perspective = {"yfov": yfov, "znear": 0.01 * scale}
    if c.right is not None:
        perspective["aspectRatio"] = aspect
    doc["cameras"] = [{"type": "perspective", "name": "camera", "perspective": perspective}]
    roots.append(len(doc["nodes"]))
    doc["nodes"].append(node)


def _lights(scene, doc, roots, scale, extensions):
    lights = []
    s = np.diag([1.0, 1.0, -1.0])
    for k, li in enumerate(scene.lights):
        rgb = np.clip(np.broadcast_to(li.color.rgb, (3,)), 0, None)
        peak = float(rgb.max())
        entry = {"name": f"light{k}", "type": "point",
                 "color": [float(x) for x in (rgb / peak if peak > 0 else rgb)],
                 "intensity": peak}
        node = {"name": f"light{k}", "extensions": {"KHR_lights_punctual": {"light": k}}}
        loc = s @ li.location * scale
        if li.spotlight is not None:
            sp = li.spotlight
            outer = math.radians(min(sp.falloff if sp.falloff is not None else 45, 90))
            inner = math.radians(sp.radius if sp.radius is not None else 30)
            inner = min(inner, outer * 0.999)
            entry["type"] = "spot"
            entry["spot"] = {"innerConeAngle": inner, "outerConeAngle": outer}
            _node_transform(node, _look_at(loc, s @ sp.point_at * scale, np.array([0.0, 1, 0])))
        else:
            node["translation"] = [float(x) for x in loc]
        lights.append(entry)
        roots.append(len(doc["nodes"]))
        doc["nodes"].append(node)
    if lights:
        extensions.add("KHR_lights_punctual")
        doc["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
