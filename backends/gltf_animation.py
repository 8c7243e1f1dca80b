"""A glTF animation of what moves with POV-Ray's clock (`--animate-frames N`).

The scene is built at N clocks from clock-from to clock-to (gencompile.animation
.keyframe_scenes) and written at each, the first being the file. A top-level object
whose own transforms M(clock) change is written in its own frame, its root node placed
by M(clock_k) (`moving`, `unmoved`, `place`). Then, object by object, the keyframes'
nodes are compared with the first's: where only nodes' translation, rotation and scale
differ (an object's transforms, an instance's centre or size, a member's transforms),
those nodes get channels (LINEAR; rotations as quaternions), keyframe k at time
clock_k - clock-from seconds. So do the camera's node and the lights' nodes. Nodes that
do not move stay static; an object that changes in more (its shape, its material, how
many members it has) stays as it is at clock-from, with a warning, as do a camera's
view angle and the lights' intensities.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import replace

import numpy as np

from gencompile.mesh import node_matrix

from .gltf_frames import node_transform, trs_batch

_FLOAT = 5126
_SKIPPED = ("span", "path")   # where a value was written: the same at every clock
_TRS = ("translation", "rotation", "scale")


def moving(scene, keyframes: list, warn) -> dict:
    """{top-level object index: ((N, 4, 4) its own transforms at the keyframes (scene
    frame), whether nothing else of it changes)} for the objects whose own transforms
    change with the clock; (None, False) for one that shears (static, with a warning)."""
    scenes = [s for _, s in keyframes]
    if any(len(s.objects) != len(scene.objects) for s in scenes):
        return {}
    out = {}
    for k, obj in enumerate(scene.objects):
        if all(same(s.objects[k].transforms, obj.transforms) for s in scenes):
            continue
        mats = np.stack([node_matrix(s.objects[k]) for s in scenes])
        if not trs_batch(mats)[3].all():
            warn(f"'{obj.name or f'object{k}'}' shears at some clock, which a glTF "
                 "animation channel cannot: it stays as it is at clock-from", obj.span)
            out[k] = None, False
            continue
        out[k] = mats, all(same(s.objects[k], obj, transforms=False) for s in scenes)
    return out


def unmoved(part, start: np.ndarray):
    """Display part `part` of an object whose own transforms are `start` (4, 4), in the
    object's own frame (its root node is then `place`d by them)."""
    inv = np.linalg.inv(start)
    if part.placements is not None:
        return replace(part, placements=np.matmul(inv, part.placements))
    v = part.vertices @ inv[:3, :3].T + inv[:3, 3]
    n = part.normals @ start[:3, :3]               # normals: the inverse transpose
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    f = part.triangles[:, ::-1] if np.linalg.det(start[:3, :3]) < 0 else part.triangles
    frame = None if part.texture_frame is None else part.texture_frame @ start
    return replace(part, vertices=v, normals=n, triangles=f, texture_frame=frame)


def place(node: dict, m: np.ndarray) -> None:
    """Put glTF-frame matrix `m` before a node's own TRS."""
    own = _node_matrix(node)
    for key in _TRS:
        node.pop(key, None)
    node_transform(node, m @ own)


def animate(w, frames: list, clocks: list, scene, moved: dict, warn) -> None:
    """Add to `w` (gltf._Writer, also frames[0]) the animation of [(writer, root_of)]
    of every keyframe; `moved` is `moving`'s."""
    views = [_View(fw) for fw, _ in frames]
    base = views[0]
    nodes = {}   # node index in the file -> its TRS matrix at each keyframe
    for k, obj in enumerate(scene.objects):
        roots = [r.get(k) for _, r in frames]
        if roots[0] is None:
            continue
        if k in moved and moved[k][0] is None:   # it shears: static, as warned
            continue
        if k in moved and moved[k][1]:   # rigid: its root node alone moves
            nodes[roots[0]] = [v.trs(r) for v, r in zip(views, roots)]
            continue
        keys = [v.key(r) if r is not None else None for v, r in zip(views, roots)]
        if all(key == keys[0] for key in keys):
            order = [v.order(r) for v, r in zip(views, roots)]
            for j, index in enumerate(order[0]):
                nodes[index] = [v.trs(o[j]) for v, o in zip(views, order)]
        else:
            warn(f"'{base.doc['nodes'][roots[0]]['name']}' changes with the clock in more "
                 "than where its parts are (its shape, its material, its members): the "
                 "glTF animation leaves it as it is at clock-from", obj.span)
    for kind in ("camera", "light"):
        found = [v.others(kind) for v in views]
        if all(len(f) == len(found[0]) for f in found):
            for j, index in enumerate(found[0]):
                nodes[index] = [v.trs(f[j]) for v, f in zip(views, found)]
    if any(v.doc.get("cameras") != base.doc.get("cameras") for v in views):
        warn("glTF cannot animate a camera's view angle: it stays as it is at clock-from",
             scene.camera.span)
    tracks = []
    for index, mats in sorted(nodes.items()):
        mats = np.stack(mats)
        if not np.allclose(mats, mats[0], atol=1e-9):
            tracks += _tracks(index, mats)
    if tracks:
        _write(w, np.abs(np.asarray(clocks, dtype=float) - clocks[0]), tracks)


class _View:
    """One keyframe's document as comparable values: a node's key is everything about
    it and its children but their TRS (meshes by their accessors' bytes)."""

    def __init__(self, w):
        self.doc, self.buf = w.doc, w.buf
        self.blob = b"".join(w.buf.chunks)

    def key(self, index: int) -> str:
        return json.dumps(self._node(index), sort_keys=True)

    def order(self, index: int) -> list:
        """The node and its descendants, depth first."""
        out = [index]
        for c in self.doc["nodes"][index].get("children", []):
            out += self.order(c)
        return out

    def trs(self, index: int) -> np.ndarray:
        return _node_matrix(self.doc["nodes"][index])

    def others(self, kind: str) -> list:
        """The camera's node, or the lights' nodes, in order."""
        return [i for i, n in enumerate(self.doc["nodes"])
                if (kind == "camera" and "camera" in n) or
                (kind == "light" and "KHR_lights_punctual" in n.get("extensions", {}))]

    def _node(self, index: int) -> dict:
        n = {k: v for k, v in self.doc["nodes"][index].items() if k not in _TRS}
        if "children" in n:
            n["children"] = [self._node(c) for c in n["children"]]
        if "mesh" in n:
            n["mesh"] = self._mesh(n["mesh"])
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        if ext:
            n["extensions"] = {"EXT_mesh_gpu_instancing": {
                a: self._accessor(i) for a, i in ext["attributes"].items()}}
        return n

    def _mesh(self, index: int) -> list:
        return [{"attributes": {a: self._accessor(i) for a, i in p["attributes"].items()},
                 "indices": self._accessor(p["indices"]),
                 "material": self.doc["materials"][p["material"]]}
                for p in self.doc["meshes"][index]["primitives"]]

    def _accessor(self, index: int) -> list:
        a = dict(self.buf.accessors[index])
        view = self.buf.views[a.pop("bufferView")]
        data = self.blob[view["byteOffset"]:view["byteOffset"] + view["byteLength"]]
        return [a, hashlib.sha256(data).hexdigest()]


def _node_matrix(node: dict) -> np.ndarray:
    """The 4x4 matrix of a glTF node's TRS."""
    x, y, z, s = node.get("rotation", [0.0, 0.0, 0.0, 1.0])
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * s), 2 * (x * z + y * s)],
                  [2 * (x * y + z * s), 1 - 2 * (x * x + z * z), 2 * (y * z - x * s)],
                  [2 * (x * z - y * s), 2 * (y * z + x * s), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * np.asarray(node.get("scale", [1.0, 1.0, 1.0]))[None, :]
    m[:3, 3] = node.get("translation", [0.0, 0.0, 0.0])
    return m


def _tracks(node: int, mats: np.ndarray) -> list:
    """[(node, path, values)] for the TRS parts of (N, 4, 4) `mats` that change."""
    t, q, s, _ = trs_batch(mats)
    for k in range(1, len(q)):   # the shorter way round: q and -q are the same rotation
        if np.dot(q[k], q[k - 1]) < 0:
            q[k] = -q[k]
    out = []
    for path, values in zip(_TRS, (t, q, s)):
        if not np.allclose(values, values[0], atol=1e-9):
            out.append((node, path, values))
    return out


def _write(w, times: np.ndarray, tracks: list) -> None:
    buf = w.buf
    kind = {3: "VEC3", 4: "VEC4"}
    inp = buf.add(times.astype(np.float32), None, "SCALAR", _FLOAT)
    a = buf.accessors[inp]
    a["min"], a["max"] = [float(np.float32(times.min()))], [float(np.float32(times.max()))]
    samplers, channels = [], []
    for node, path, values in tracks:
        out = buf.add(values.astype(np.float32), None, kind[values.shape[1]], _FLOAT)
        samplers.append({"input": inp, "output": out, "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})
    for view in {buf.accessors[s[k]]["bufferView"] for s in samplers for k in ("input", "output")}:
        buf.views[view].pop("target", None)
    w.doc["animations"] = [{"name": "clock", "samplers": samplers, "channels": channels}]


def same(a, b, transforms: bool = True) -> bool:
    """Whether two IR values are equal (dataclasses field by field, arrays by value,
    spans ignored); with `transforms` False, the top node's own transforms are not
    compared."""
    if a is b:
        return True
    if type(a) is not type(b):
        return False
    if dataclasses.is_dataclass(a):
        return all(same(getattr(a, f.name), getattr(b, f.name))
                   for f in dataclasses.fields(a)
                   if f.name not in _SKIPPED and (transforms or f.name != "transforms"))
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and bool(np.array_equal(a, b))
    return bool(a == b)
