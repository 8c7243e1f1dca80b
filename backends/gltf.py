"""glTF 2.0, as .gltf (JSON with an embedded buffer) or .glb (binary).

Right-handed and y up: POV-Ray's z is negated and triangle winding reversed, so faces
stay outward; curved surfaces have vertex normals (normalized bytes,
KHR_mesh_quantization), flat-shaded faces none, which viewers shade flat (see
_Writer.geometry). An instance set is one mesh shared by one node per instance (or one
EXT_mesh_gpu_instancing node), its colours per instance kept (COLOUR_MESHES_MAX).
Materials map to PBR by the table in gencompile.pbr, double-sided where the camera is
inside the mesh; the camera becomes a perspective camera with the same vertical field
of view; lights use KHR_lights_punctual, in candela by light_intensity's rule;
background and ambient light go into the scene's extras (gltf_view); an image_map is
a texture (gltf_textures); --animate-frames adds the clock's animation (gltf_animation).
"""
from __future__ import annotations

import base64
import json
import struct
from dataclasses import replace

import numpy as np

from gencompile import ir
from gencompile.display import texture_image
from gencompile.mesh import to_frame
from gencompile.pbr import pbr
from gencompile.text import source_name

from . import _meshio, gltf_animation, gltf_frames, gltf_looks, gltf_textures, gltf_view
from .gltf_view import light_intensity  # noqa: F401  (the rule, for callers)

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
    if doc.get("buffers"):   # a scene with nothing to mesh has no buffer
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


    def add_bytes(self, data: bytes) -> int:
        """A buffer view of raw bytes (an image), without an accessor."""
        pad = -self.size % 4
        if pad:
            self.chunks.append(b"\0" * pad)
            self.size += pad
        self.views.append({"buffer": 0, "byteOffset": self.size, "byteLength": len(data)})
        self.chunks.append(data)
        self.size += len(data)
        return len(self.views) - 1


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


def build(scene: ir.Scene, options: dict, result):
    """(glTF JSON document, binary buffer); the camera is a perspective one (lowering).
    With `keyframes` (compile_result's, of animate_frames), the scene is built at each
    and what moves between them becomes the animation (gltf_animation)."""
    keyframes = _keyframes(options)
    moving = gltf_animation.moving(scene, keyframes, result.warn) if keyframes else {}
    w, root_of = _scene_nodes(scene, options, result,
                              {k: m[0] for k, (m, _) in moving.items() if m is not None})
    if keyframes:
        from gencompile.result import Result
        frames = [(w, root_of)] + [
            _scene_nodes(s, options, Result(),
                         {k: m[j] for k, (m, _) in moving.items() if m is not None})
            for j, (_, s) in enumerate(keyframes) if j]
        gltf_animation.animate(w, frames, [c for c, _ in keyframes], scene, moving,
                               result.warn)
    doc, buf = w.doc, w.buf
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


def _scene_nodes(scene: ir.Scene, options: dict, result, moved: dict):
    """(the _Writer of the scene's nodes, meshes, camera and lights, {top-level object
    index: its root node}); the objects in `moved` ({index: their own transforms}) are
    written in their own frame, their root nodes placed by those transforms."""
    scale = float(options.get("scale", 1.0))
    parts = _meshio.parts(scene, options, result, textures=True)
    w = _Writer(scene, options)
    doc = w.doc
    roots = doc["scenes"][0]["nodes"]
    camera = np.asarray(scene.camera.location, dtype=float)
    group_node = None
    root_of = {}   # top-level object index -> its root node
    for p in parts:
        inside = p.double_sided or _meshio.contains_point(p, camera)
        if p.top in moved:
            p = gltf_animation.unmoved(p, moved[p.top])
        node = w.part(p, inside)
        if p.group is None:
            group_node = None
            roots.append(node)
            root_of[p.top] = node
            continue
        if group_node is None or doc["nodes"][group_node]["name"] != p.group:
            group_node = len(doc["nodes"])
            doc["nodes"].append({"name": p.group, "children": []})
            roots.append(group_node)
            root_of[p.top] = group_node
        doc["nodes"][group_node]["children"].append(node)
    for k, m in moved.items():
        if k in root_of:
            gltf_animation.place(doc["nodes"][root_of[k]],
                                 gltf_frames.placement_matrix(m, scale))
    gltf_view.camera(scene, doc, roots, scale)
    lit = [p for p in parts if not _self_lit(p.material, scene.default_finish)]
    gltf_view.lights(scene, doc, roots, scale, w.extensions, _meshio.placed_bounds(lit or parts))
    gltf_view.surroundings(scene, doc)
    gltf_looks.warn_lost(scene, result.warn)
    return w, root_of


def _keyframes(options: dict) -> list:
    """The [(clock, scene)] of `animate_frames`, lowered as the scene is (or [])."""
    if not options.get("keyframes"):
        return []
    from gencompile import lowering
    from gencompile.result import Result
    return [(c, lowering.lower(s, SUPPORTS, Result(), options))
            for c, s in options["keyframes"]]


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
        self.textures = gltf_textures.Textures(self.doc, self.buf)

    def material(self, m, double_sided: bool, rgb=None, thickness: float = 0.0,
                 texture: int | None = None) -> int:
        """The index of the glTF material of scene material `m` (made at its first use);
        with `texture`, its image_map's texture gives the colour."""
        q = pbr(gltf_textures.white(m) if texture is not None else m,
                self.scene.default_finish)
        if q.attenuation is not None:   # KHR_materials_volume: with the mesh's thickness
            q = replace(q, attenuation=q.attenuation + (round(thickness, 6),))
        if rgb is not None:
            q = replace(q, base_color=tuple(float(x) for x in rgb) + q.base_color[3:])
        name = _meshio.material_name(m, len(self._materials)) if rgb is None else \
            "rgb(" + ",".join(f"{x:.3g}" for x in rgb) + ")"
        key = (name, q, double_sided, texture)
        if key not in self._materials:
            entry = {"name": name, "pbrMetallicRoughness": {
                "baseColorFactor": [round(x, 6) for x in q.base_color],
                "metallicFactor": round(q.metallic, 6), "roughnessFactor": round(q.roughness, 6)}}
            if any(q.emissive):
                entry["emissiveFactor"] = [round(x, 6) for x in q.emissive]
            if texture is not None:
                gltf_textures.material_texture(entry, texture, q, texture_image(m).path)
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

    def geometry(self, v, f, n, uv=None) -> list:
        """A mesh's primitives (attributes and indices in the buffer, shared by meshes).

        Faces shaded flat (all three vertex normals are the face's) go into a primitive
        without normals, which viewers shade flat, as glTF asks of them; the rest into
        one with normals, as normalized bytes (KHR_mesh_quantization). The two share one
        POSITION accessor, each position written once (the flat faces' corners welded to
        the curved faces' vertices where they meet, as along an extruded glyph's
        outline), so normals cost 4 bytes per vertex and no repeated positions but
        where a crease splits a curved surface's normals.
        """
        flat = _flat_faces(v, f, n)
        # a vertex is its position and texture coordinates: welded by both
        rows = v.astype(np.float32) if uv is None else \
            np.hstack([v.astype(np.float32), uv.astype(np.float32)])
        if flat.all():
            vv, ff = _weld(rows, f)
            return [self._primitive(vv, ff, None)]
        used, fc = np.unique(f[~flat], return_inverse=True)
        if not flat.any():
            return [self._primitive(rows[used], fc.reshape(-1, 3), n[used])]
        vv, nn, ff = _shared_vertices(rows, n, used, f[flat])
        curved = self._primitive(vv, fc.reshape(-1, 3), nn)
        return [curved, self._primitive(None, ff, None, curved["attributes"])]

    def _primitive(self, rows, f, n, shared: dict | None = None) -> dict:
        """A primitive of vertex `rows` (positions, then any texture coordinates),
        triangles `f` and normals `n` (None: shaded flat); with `shared`, another
        primitive's POSITION and TEXCOORD_0 instead of `rows`."""
        buf = self.buf
        if shared is not None:
            attrs = {k: shared[k] for k in ("POSITION", "TEXCOORD_0") if k in shared}
        else:
            attrs = {"POSITION": buf.add(rows[:, :3], _ARRAY_BUFFER, "VEC3", _FLOAT,
                                         minmax=True)}
            if rows.shape[1] > 3:
                attrs["TEXCOORD_0"] = buf.add(rows[:, 3:5], _ARRAY_BUFFER, "VEC2", _FLOAT)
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
        v, f, n, uv = p.vertices, p.triangles, p.normals, None
        tex = self.textures.texture(p.material) if p.texture_frame is not None else None
        if tex is not None:
            v, f, n, uv = gltf_textures.image_uvs(v, f, n, p.texture_frame,
                                                  texture_image(p.material).map_type)
        v, f = to_frame(v, f, "gltf", self.scale)
        n = to_frame(n, f, "gltf")[0]
        thick = gltf_looks.thickness(v)
        geometry = self.geometry(v, f, n, uv)
        if p.placements is None:
            return self.node({"name": p.name, "mesh": self.mesh(
                p.name, geometry, self.material(p.material, double_sided, thickness=thick,
                                                texture=tex))})
        count = len(p.placements)
        t, q, sc, ok = gltf_frames.placements_trs(p.placements, self.scale)
        if p.instance_colors is None:
            groups = [(None, np.arange(count))]
        else:
            groups = _colour_groups(p.instance_colors)
        if groups is None:        # many colours: per-instance colours on GPU instancing
            if ok.all():
                return self._gpu_node(p.name, geometry,
                                      self.material(p.material, double_sided, thickness=thick,
                                                    texture=tex),
                                      t, q, sc, p.instance_colors)
            groups = [(p.instance_colors[k], np.array([k])) for k in range(count)]
        meshes = np.zeros(count, dtype=np.int64)
        group_meshes = []
        for rgb, idx in groups:
            mi = self.mesh(p.name, geometry,
                           self.material(p.material, double_sided, rgb, thick, tex))
            meshes[idx] = mi
            group_meshes.append(mi)
        if count == 1 and ok[0]:
            entry = {"name": p.name, "mesh": int(meshes[0])}
            gltf_frames.node_transform(
                entry, gltf_frames.placement_matrix(p.placements[0], self.scale))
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
            m = gltf_frames.placement_matrix(p.placements[rest[j]], self.scale)
            vv = v @ m[:3, :3].T + m[:3, 3]
            nn = n @ np.linalg.inv(m[:3, :3])
            nn /= np.maximum(np.linalg.norm(nn, axis=1, keepdims=True), 1e-300)
            ff = f[:, ::-1] if np.linalg.det(m[:3, :3]) < 0 else f
            node = self.doc["nodes"][first + int(j)]
            material = self.doc["meshes"][int(meshes[rest[j]])]["primitives"][0]["material"]
            node["mesh"] = self.mesh(node["name"], self.geometry(vv, ff, nn, uv), material)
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


def _shared_vertices(v, n, used, flat_faces):
    """(vertex rows float32, normals, flat faces re-indexed) of one vertex array for a
    mesh's curved and flat faces, `v` the rows (positions, then any texture
    coordinates): the curved faces' vertices `used` (in order, so their re-indexed faces
    stay valid), then the flat corners' rows that no curved vertex has, once each. Flat
    corners take the first vertex of their row."""
    vc = v[used].astype(np.float32)
    corners = v[flat_faces.ravel()].astype(np.float32)
    uniq, first, inverse = np.unique(np.concatenate([vc, corners]), axis=0,
                                     return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    new = np.nonzero(first >= len(vc))[0]              # positions of flat faces only
    index = first.copy()
    index[new] = len(vc) + np.arange(len(new))
    source = flat_faces.ravel()[first[new] - len(vc)]   # a vertex of each, for its normal
    positions = np.concatenate([vc, uniq[new]])
    normals = np.concatenate([n[used], n[source]])
    return positions, normals, index[inverse[len(vc):]].reshape(-1, 3)


def _weld(v: np.ndarray, f: np.ndarray):
    """(distinct rows of `v` (positions, any texture coordinates) among those `f` uses,
    `f` re-indexed to them)."""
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

