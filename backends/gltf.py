"""glTF 2.0, as .gltf (JSON with an embedded buffer) or .glb (binary).

Right-handed and y up: POV-Ray's z is negated and triangle winding reversed, so faces
stay outward; curved surfaces have vertex normals (normalized bytes,
KHR_mesh_quantization), flat-shaded faces none, which viewers shade flat (see
_Writer.geometry). An instance set is one mesh shared by one node per instance (or one
EXT_mesh_gpu_instancing node), its colours per instance kept (COLOUR_MESHES_MAX).
Materials map to PBR by the table in gencompile.pbr, double-sided where the camera is
inside the mesh; the camera becomes a perspective camera with the same vertical field
of view; lights use KHR_lights_punctual, in candela by light_intensity's rule;
background and ambient light go into the scene's extras.
"""
from __future__ import annotations

import base64
import json
import math
import struct
from dataclasses import replace

import numpy as np

from gencompile import ir
from gencompile.mesh import FRAMES, matrix_to_frame, to_frame
from gencompile.pbr import ambient_weight, diffuse_weight, pbr
from gencompile.text import source_name

from . import _meshio, gltf_looks

NAME = "glb"
EXTENSIONS = (".glb",)
DESCRIPTION = "glTF 2.0 binary (y up, PBR materials, camera, KHR_lights_punctual)"
# glTF has perspective cameras only: gencompile.lowering gives it the nearest one.
SUPPORTS = dict(_meshio.SUPPORTS, cameras=("perspective",))

# Instance sets at least this large use EXT_mesh_gpu_instancing (one node, binary
# per-instance TRS); smaller ones get one node per instance, which every viewer reads.
GPU_INSTANCING_MIN = 100_000

# An instance set whose colour varies gets one mesh (sharing one geometry) per distinct
# colour while it has at most this many, which every viewer reads; with more, one
# EXT_mesh_gpu_instancing node carries each instance's colour in `_COLOR_0`, so the file
# grows with the instances, not with their triangles.
COLOUR_MESHES_MAX = 64

_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_BYTE, _FLOAT, _UINT32 = 5120, 5126, 5125

# A face is shaded flat when each of its vertex normals is within this cosine of its own.
FLAT_COS = 0.99999
# Byte normals' lengths stay this close to 1: the glTF-Validator flags |1 - length| > 0.00674.
_UNIT_TOLERANCE = 0.006


def emit(scene, options: dict | None = None, result=None) -> bytes:
    """The scene as a .glb."""
    doc, blob = build(scene, {} if options is None else options, _meshio.result_of(result))
    return glb_bytes(doc, blob)


def emit_gltf(scene, options: dict | None = None, result=None) -> bytes:
    """The scene as a .gltf with its buffer embedded as a data URI."""
    doc, blob = build(scene, {} if options is None else options, _meshio.result_of(result))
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

    def add(self, array: np.ndarray, target: int, kind: str, ctype: int, minmax=False,
            stride: int | None = None) -> int:
        """An accessor of `array`'s rows in a new buffer view. With `stride` (bytes per
        row, when the rows are padded: `array` holds the padding), the accessor reads
        the first columns of each row as normalized integers."""
        data = np.ascontiguousarray(array).tobytes()
        pad = -self.size % 4
        if pad:
            self.chunks.append(b"\0" * pad)
            self.size += pad
        self.views.append({"buffer": 0, "byteOffset": self.size, "byteLength": len(data),
                           "target": target})
        if stride is not None:
            self.views[-1]["byteStride"] = stride
        self.chunks.append(data)
        self.size += len(data)
        acc = {"bufferView": len(self.views) - 1, "componentType": ctype,
               "count": int(array.shape[0] if kind != "SCALAR" else array.size), "type": kind}
        if stride is not None:
            acc["normalized"] = True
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


def _placement_matrix(m: np.ndarray, scale: float) -> np.ndarray:
    """A placement (scene frame) as a 4x4 matrix in glTF's frame and units."""
    m = matrix_to_frame(m, "gltf")
    m[..., :3, 3] *= scale
    return m


def _placements_trs(placements: np.ndarray, scale: float):
    """_trs_batch of (N, 4, 4) placements in glTF's frame and units. Those that only
    scale and move (a sphere set's) keep their scales, and their translations have z
    negated, without the (N, 4, 4) matrices being converted."""
    plain = _scale_and_move(placements)
    t = placements[:, :3, 3] * (np.diag(FRAMES["gltf"]) * scale)
    s = np.stack([placements[:, 0, 0], placements[:, 1, 1], placements[:, 2, 2]], axis=1)
    q = np.zeros((len(placements), 4))
    q[:, 3] = 1
    ok = np.ones(len(placements), dtype=bool)
    if not plain.all():
        rest = ~plain
        _, q[rest], s[rest], ok[rest] = _trs_batch(_placement_matrix(placements[rest], scale))
    return t, q, s, ok


def _scale_and_move(mats: np.ndarray) -> np.ndarray:
    """Which (N, 4, 4) matrices have a 3x3 part that is diagonal and positive."""
    plain = (mats[:, 0, 0] > 0) & (mats[:, 1, 1] > 0) & (mats[:, 2, 2] > 0)
    for i, j in ((0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)):
        plain &= mats[:, i, j] == 0
    return plain


def _trs_batch(mats: np.ndarray):
    """(translations, quaternions xyzw, scales, decomposable mask) of (N, 4, 4) matrices
    (polar decomposition of the columns); a matrix that shears is not decomposable."""
    t = mats[:, :3, 3]
    a = mats[:, :3, :3]
    s = np.linalg.norm(a, axis=1)                      # column norms, (N, 3)
    ok = np.all(s > 1e-12, axis=1)
    r = a / np.where(s > 1e-12, s, 1)[:, None, :]
    flip = np.linalg.det(r) < 0
    s[flip, 0] *= -1
    r[flip, :, 0] *= -1
    ok &= np.all(np.abs(np.matmul(r.transpose(0, 2, 1), r) - np.eye(3)) < 1e-6, axis=(1, 2))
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


def _instance_nodes(name, indices, meshes: np.ndarray, t, q, s, ok) -> list:
    """One glTF node per instance, `name[indices[k]]`, with mesh `meshes[k]` and only
    the TRS parts that differ from identity."""
    has_t = ~np.all(np.abs(t) < 1e-12, axis=1)
    has_q = ~np.all(np.abs(q - [0, 0, 0, 1]) < 1e-9, axis=1)
    has_s = ~np.all(np.abs(s - 1) < 1e-9, axis=1)
    tl, ql, sl, ml, il = t.tolist(), q.tolist(), s.tolist(), meshes.tolist(), indices.tolist()
    nodes = []
    for k in range(len(t)):
        node = {"name": f"{name}[{il[k]}]"}
        if ok[k]:
            node["mesh"] = ml[k]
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


def build(scene: ir.Scene, options: dict, result):
    """(glTF JSON document, binary buffer); the camera is a perspective one (lowering)."""
    scale = float(options.get("scale", 1.0))
    parts = _meshio.parts(scene, options, result)
    w = _Writer(scene, options)
    doc, buf = w.doc, w.buf
    roots = doc["scenes"][0]["nodes"]
    camera = np.asarray(scene.camera.location, dtype=float)
    group_node = None
    for p in parts:
        node = w.part(p, p.double_sided or _meshio.contains_point(p, camera))
        if p.group is None:
            group_node = None
            roots.append(node)
            continue
        if group_node is None or doc["nodes"][group_node]["name"] != p.group:
            group_node = len(doc["nodes"])
            doc["nodes"].append({"name": p.group, "children": []})
            roots.append(group_node)
        doc["nodes"][group_node]["children"].append(node)

    _camera(scene, doc, roots, scale)
    lit = [p for p in parts if not _self_lit(p.material, scene.default_finish)]
    _lights(scene, doc, roots, scale, w.extensions, _meshio.placed_bounds(lit or parts))
    _surroundings(scene, doc)
    gltf_looks.warn_lost(scene, result.warn)
    if w.extensions:
        doc["extensionsUsed"] = sorted(w.extensions)
    if w.required:   # without it, a viewer would show one instance
        doc["extensionsRequired"] = sorted(w.required)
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


class _Writer:
    """Accumulates one document's nodes, meshes, materials and buffer."""

    def __init__(self, scene: ir.Scene, options: dict):
        self.scene = scene
        self.scale = float(options.get("scale", 1.0))
        self.gpu_min = options.get("gpu_instancing_min", GPU_INSTANCING_MIN)
        self.buf = _Buffer()
        self.doc = {"asset": {"version": "2.0", "generator": "gencompile"},
                    "scene": 0, "scenes": [{"name": source_name(scene.source_file), "nodes": []}],
                    "nodes": [], "meshes": [], "materials": []}
        self.extensions: set = set()
        self.required: set = set()
        self._materials: dict = {}

    def material(self, m, double_sided: bool, rgb=None, thickness: float = 0.0) -> int:
        q = pbr(m, self.scene.default_finish)
        if q.attenuation is not None:   # KHR_materials_volume: with the mesh's thickness
            q = replace(q, attenuation=q.attenuation + (round(thickness, 6),))
        if rgb is not None:
            q = replace(q, base_color=tuple(float(x) for x in rgb) + q.base_color[3:])
        name = _meshio.material_name(m, len(self._materials)) if rgb is None else \
            "rgb(" + ",".join(f"{x:.3g}" for x in rgb) + ")"
        key = (name, q, double_sided)
        if key not in self._materials:
            entry = {"name": name, "pbrMetallicRoughness": {
                "baseColorFactor": [round(x, 6) for x in q.base_color],
                "metallicFactor": round(q.metallic, 6), "roughnessFactor": round(q.roughness, 6)}}
            if any(q.emissive):
                entry["emissiveFactor"] = [round(x, 6) for x in q.emissive]
            if q.base_color[3] < 1:
                entry["alphaMode"] = "BLEND"
            if q.specular == 0:   # POV-Ray draws no highlight: no dielectric reflection
                entry["extensions"] = {"KHR_materials_specular": {"specularFactor": 0}}
                self.extensions.add("KHR_materials_specular")
            gltf_looks.material_extensions(entry, q, self.extensions)
            if double_sided:
                entry["doubleSided"] = True
            self._materials[key] = len(self.doc["materials"])
            self.doc["materials"].append(entry)
        return self._materials[key]

    def geometry(self, v, f, n) -> list:
        """A mesh's primitives (attributes and indices in the buffer, shared by meshes).

        Faces shaded flat (all three vertex normals are the face's) go into a primitive
        without normals and with its corners welded, which viewers shade flat, as glTF
        asks of them; the rest into one with normals, as normalized bytes
        (KHR_mesh_quantization). So normals cost 4 bytes per vertex of curved surfaces.
        """
        flat = _flat_faces(v, f, n)
        primitives = []
        if not flat.all():
            used, ff = np.unique(f[~flat], return_inverse=True)
            primitives.append(self._primitive(v[used], ff.reshape(-1, 3), n[used]))
        if flat.any():
            vv, ff = _weld(v.astype(np.float32), f[flat])
            primitives.append(self._primitive(vv, ff, None))
        return primitives

    def _primitive(self, v, f, n) -> dict:
        buf = self.buf
        attrs = {"POSITION": buf.add(v.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT,
                                     minmax=True)}
        if n is not None:
            attrs["NORMAL"] = buf.add(_byte_normals(n), _ARRAY_BUFFER, "VEC3", _BYTE, stride=4)
            self.extensions.add("KHR_mesh_quantization")
            self.required.add("KHR_mesh_quantization")   # byte normals are not core glTF
        return {"attributes": attrs, "indices": buf.add(
            f.astype(np.uint32).ravel(), _ELEMENT_ARRAY_BUFFER, "SCALAR", _UINT32)}

    def mesh(self, name, geometry: list, material: int) -> int:
        self.doc["meshes"].append({"name": name, "primitives": [
            {"attributes": dict(p["attributes"]), "indices": p["indices"], "material": material}
            for p in geometry]})
        return len(self.doc["meshes"]) - 1

    def node(self, entry: dict) -> int:
        self.doc["nodes"].append(entry)
        return len(self.doc["nodes"]) - 1

    def part(self, p, double_sided: bool) -> int:
        """The nodes of one part; returns the index of its root node."""
        v, f = to_frame(p.vertices, p.triangles, "gltf", self.scale)
        n = to_frame(p.normals, p.triangles, "gltf")[0]
        thick = gltf_looks.thickness(v)
        geometry = self.geometry(v, f, n)
        if p.placements is None:
            return self.node({"name": p.name, "mesh": self.mesh(
                p.name, geometry, self.material(p.material, double_sided, thickness=thick))})
        count = len(p.placements)
        t, q, sc, ok = _placements_trs(p.placements, self.scale)
        if p.instance_colors is None:
            groups = [(None, np.arange(count))]
        else:
            groups = _colour_groups(p.instance_colors)
        if groups is None:        # many colours: per-instance colours on GPU instancing
            if ok.all():
                return self._gpu_node(p.name, geometry,
                                      self.material(p.material, double_sided, thickness=thick),
                                      t, q, sc, p.instance_colors)
            groups = [(p.instance_colors[k], np.array([k])) for k in range(count)]
        meshes = np.zeros(count, dtype=np.int64)
        group_meshes = []
        for rgb, idx in groups:
            mi = self.mesh(p.name, geometry, self.material(p.material, double_sided, rgb, thick))
            meshes[idx] = mi
            group_meshes.append(mi)
        if count == 1 and ok[0]:
            entry = {"name": p.name, "mesh": int(meshes[0])}
            _node_transform(entry, _placement_matrix(p.placements[0], self.scale))
            return self.node(entry)
        parent = {"name": p.name, "children": []}
        root = self.node(parent)
        for j, ((rgb, idx), mi) in enumerate(zip(groups, group_meshes)):
            if len(idx) >= self.gpu_min and ok[idx].all():
                name = p.name if len(groups) == 1 else f"{p.name}:{j}"
                parent["children"].append(self._gpu_node(name, None, None, t[idx], q[idx],
                                                         sc[idx], None, mesh=mi))
                meshes[idx] = -1
        rest = np.nonzero(meshes >= 0)[0]
        first = len(self.doc["nodes"])
        self.doc["nodes"].extend(_instance_nodes(p.name, rest, meshes[rest], t[rest], q[rest],
                                                 sc[rest], ok[rest]))
        parent["children"] += list(range(first, len(self.doc["nodes"])))
        for j in np.nonzero(~ok[rest])[0]:   # a shear: bake it into this instance's vertices
            m = _placement_matrix(p.placements[rest[j]], self.scale)
            vv = v @ m[:3, :3].T + m[:3, 3]
            nn = n @ np.linalg.inv(m[:3, :3])
            nn /= np.maximum(np.linalg.norm(nn, axis=1, keepdims=True), 1e-300)
            ff = f[:, ::-1] if np.linalg.det(m[:3, :3]) < 0 else f
            node = self.doc["nodes"][first + int(j)]
            material = self.doc["meshes"][int(meshes[rest[j]])]["primitives"][0]["material"]
            node["mesh"] = self.mesh(node["name"], self.geometry(vv, ff, nn), material)
        return root

    def _gpu_node(self, name, geometry, material, t, q, s, colors, mesh=None) -> int:
        """One node drawing every instance: EXT_mesh_gpu_instancing, with `_COLOR_0`
        (which three.js reads as instance colours) when colours vary."""
        buf = self.buf
        attrs = {"TRANSLATION": buf.add(t.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT),
                 "ROTATION": buf.add(q.astype(np.float32), _ARRAY_BUFFER, "VEC4", _FLOAT),
                 "SCALE": buf.add(s.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT)}
        if colors is not None:
            attrs["_COLOR_0"] = buf.add(colors.astype(np.float32), _ARRAY_BUFFER, "VEC3", _FLOAT)
        for a in attrs.values():
            buf.views[buf.accessors[a]["bufferView"]].pop("target")
        self.extensions.add("EXT_mesh_gpu_instancing")
        self.required.add("EXT_mesh_gpu_instancing")
        if mesh is None:
            mesh = self.mesh(name, geometry, material)
        return self.node({"name": name, "mesh": mesh,
                          "extensions": {"EXT_mesh_gpu_instancing": {"attributes": attrs}}})


def _flat_faces(v: np.ndarray, f: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Which triangles have all three vertex normals equal to their own (FLAT_COS)."""
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    length = np.linalg.norm(fn, axis=1, keepdims=True)
    fn = fn / np.where(length > 0, length, 1)
    cos = np.einsum("tkc,tc->tk", n[f], fn)
    return (length[:, 0] > 0) & np.all(cos > FLAT_COS, axis=1)


def _weld(v: np.ndarray, f: np.ndarray):
    """(distinct positions among those `f` uses, `f` re-indexed to them)."""
    uniq, inverse = np.unique(v[f.ravel()], axis=0, return_inverse=True)
    return uniq, inverse.reshape(-1, 3)


def _byte_normals(n: np.ndarray) -> np.ndarray:
    """Unit normals as normalized signed bytes, padded to 4 per vertex: of the 27 byte
    vectors around each rounded normal, the nearest in angle whose length is within the
    validator's tolerance of 1 (there always is one, at most 0.4 degrees away)."""
    base = np.round(n * 127.0)
    offsets = np.array(np.meshgrid([0, -1, 1], [0, -1, 1], [0, -1, 1], indexing="ij")
                       ).reshape(3, -1).T                          # (27, 3), (0,0,0) first
    cand = np.clip(base[:, None, :] + offsets[None], -127, 127)    # (V, 27, 3)
    length = np.linalg.norm(cand, axis=2)
    cos = np.einsum("vkc,vc->vk", cand, n) / np.maximum(length, 1e-9)
    cos[np.abs(length / 127.0 - 1) > _UNIT_TOLERANCE] = -2
    best = cand[np.arange(len(n)), np.argmax(cos, axis=1)]
    out = np.zeros((len(n), 4), dtype=np.int8)
    out[:, :3] = best
    return out


def _self_lit(material, default_finish) -> bool:
    """Whether a material glows by itself (stars, a sky), so lights do not show on it."""
    return any(pbr(material, default_finish).emissive)


def _colour_groups(colors: np.ndarray):
    """[(rgb, instance indices)] per distinct colour, or None when there are more than
    COLOUR_MESHES_MAX of them (then the colours go on the instances, see the module)."""
    def keys(c):
        q = np.round(np.clip(c, 0, 1) * 1e6).astype(np.int64)    # 6 decimals, as written
        return q, (q[:, 0] * 1_000_001 + q[:, 1]) * 1_000_001 + q[:, 2]
    if len(np.unique(keys(colors[:4096])[1])) > COLOUR_MESHES_MAX:   # most sets end here
        return None
    q, key = keys(colors)
    uniq, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    if len(uniq) > COLOUR_MESHES_MAX:
        return None
    return [(q[first[j]] / 1e6, np.nonzero(inverse == j)[0]) for j in range(len(uniq))]


def _camera(scene, doc, roots, scale):
    """The perspective camera (gencompile.lowering made any other kind perspective)."""
    c = scene.camera
    up = c.sky if c.sky is not None else (c.up if c.up is not None else np.array([0.0, 1, 0]))
    # Without `right`, the SDL fits the image's aspect ratio (POV-Ray's 1.33 at 4:3), so
    # the glTF camera leaves aspectRatio to the viewport; an `angle` (POV-Ray's
    # horizontal view) is turned into yfov at the default 640x480.
    up_len = float(np.linalg.norm(c.up)) if c.up is not None else 1.0
    right_len = float(np.linalg.norm(c.right)) if c.right is not None else 1.33 * up_len
    aspect = right_len / up_len
    if c.angle is not None:
        hfov = c.angle
    else:
        hfov = math.degrees(2 * math.atan(right_len / 2))   # POV-Ray's direction length 1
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


def light_intensity(light: ir.Light, bounds, scale: float = 1.0,
                    diffuse: float = 0.6) -> float:
    """A POV-Ray light's KHR_lights_punctual intensity in candela (see the README).

    POV-Ray's lights do not fade with distance: a surface facing a light of colour c
    reflects pigment * c * diffuse whatever the distance. A punctual light's
    illuminance falls off as I/d^2, and viewers shade a Lambertian surface of albedo
    `pigment` with illuminance/pi, so the light gets I = c * diffuse * pi * d^2, with d
    the distance from the light to the centre of the box around the scene's meshes (in
    output units) and `diffuse` the scene's default finish's: the objects there are
    lit as brightly as in POV-Ray, nearer ones more, farther ones less.
    """
    peak = float(np.max(np.clip(np.broadcast_to(light.color.rgb, (3,)), 0, None)))
    if bounds is None:
        return peak
    centre = (bounds[0] + bounds[1]) / 2
    d = float(np.linalg.norm(np.asarray(light.location, dtype=float) - centre)) * scale
    return peak * diffuse * math.pi * max(d, 1e-3 * scale) ** 2


def _lights(scene, doc, roots, scale, extensions, bounds):
    lights = []
    s = np.diag([1.0, 1.0, -1.0])
    diffuse = diffuse_weight(scene.default_finish)
    for k, li in enumerate(scene.lights):
        rgb = np.clip(np.broadcast_to(li.color.rgb, (3,)), 0, None)
        peak = float(rgb.max())
        entry = {"name": f"light{k}", "type": "point",
                 "color": [float(x) for x in (rgb / peak if peak > 0 else rgb)],
                 "intensity": round(light_intensity(li, bounds, scale, diffuse), 6)}
        node = {"name": f"light{k}", "extensions": {"KHR_lights_punctual": {"light": k}}}
        loc = s @ li.location * scale
        aim = gltf_looks.directional(li)
        if aim is not None:   # a parallel light: glTF's directional light shines along -z
            entry["type"] = "directional"
            entry["intensity"] = round(peak * diffuse * math.pi, 6)   # lux: no distance
            _node_transform(node, _look_at(loc, loc + s @ aim, np.array([0.0, 1, 0])))
        elif li.spotlight is not None:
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


def _surroundings(scene, doc):
    """The background and ambient light, which glTF has no place for, kept as the
    scene's `extras` for tools that want them (viewers ignore them). `ambient` is the
    uniform light POV-Ray's ambient term adds: the default finish's ambient times the
    ambient light (0.1 x white unless set), which a viewer's environment of that radiance
    reproduces."""
    extras = {}
    if scene.background is not None:
        extras["background"] = [round(float(x), 6) for x in
                                np.broadcast_to(scene.background.rgb, (3,))]
    ambient = scene.settings.ambient_light if scene.settings is not None else None
    if ambient is not None:
        extras["ambient_light"] = [round(float(x), 6) for x in np.broadcast_to(ambient.rgb, (3,))]
    light = np.broadcast_to(ambient.rgb, (3,)) if ambient is not None else np.ones(3)
    extras["ambient"] = [round(float(x), 6) for x in
                         np.clip(light, 0, None) * ambient_weight(scene.default_finish)]
    doc["scenes"][0]["extras"] = extras
