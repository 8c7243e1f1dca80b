"""A glTF animation of what moves with POV-Ray's clock (`--animate-frames N`).

The scene is built at N clocks from clock-from to clock-to (gencompile.animation
.keyframe_scenes); the file's meshes are those of the first. A top-level object whose
IR differs between the keyframes only in its own transforms M(clock) gets channels on
its root node (translation, rotation as quaternions, scale: those that change), the node
at keyframe k being M(clock_k) M(clock_from)^-1 times its own TRS; the camera's node is
animated the same way when the camera moves. Samplers are LINEAR, keyframe k at time
clock_k - clock_from seconds. Everything else stays static; an object that changes in
more than its transforms (its shape, its material, its members) stays as it is at
clock-from, with a warning, as do lights that move and a camera whose view angle changes.
"""
from __future__ import annotations

import dataclasses
from dataclasses import replace

import numpy as np

from gencompile.mesh import node_matrix

from .gltf_frames import node_transform, placement_matrix, trs_batch

_FLOAT = 5126
_SKIPPED = ("span", "path")   # where a value was written: the same at every clock


def plan(scene, keyframes: list, warn) -> dict:
    """{top-level object index: (N, 4, 4) its own transforms M(clock_k), scene frame}
    for the objects that move with the clock by their transforms alone; a warning for
    those that change otherwise."""
    scenes = [s for _, s in keyframes]
    if any(len(s.objects) != len(scene.objects) for s in scenes):
        warn("the clock changes how many objects the scene has: the glTF animation "
             "leaves every object as it is at clock-from", None)
        return {}
    out = {}
    for k, obj in enumerate(scene.objects):
        others = [s.objects[k] for s in scenes]
        if all(same(o, obj) for o in others):
            continue
        name = obj.name or f"object{k}"
        if not all(same(o, obj, transforms=False) for o in others):
            warn(f"'{name}' changes with the clock in more than its transforms: the glTF "
                 "animation leaves it as it is at clock-from", obj.span)
            continue
        mats = np.stack([node_matrix(o) for o in others])
        if not trs_batch(mats)[3].all():
            warn(f"'{name}' shears at some clock, which a glTF animation channel cannot: "
                 "it stays as it is at clock-from", obj.span)
            continue
        out[k] = mats
    return out


def unmoved(part, start: np.ndarray):
    """Display part `part` of an object whose own transforms are `start` (4, 4) at
    clock-from, in the object's own frame: its node then takes the transforms."""
    inv = np.linalg.inv(start)
    if part.placements is not None:
        return replace(part, placements=np.matmul(inv, part.placements))
    v = part.vertices @ inv[:3, :3].T + inv[:3, 3]
    n = part.normals @ start[:3, :3]               # normals: the inverse transpose
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    f = part.triangles[:, ::-1] if np.linalg.det(start[:3, :3]) < 0 else part.triangles
    frame = None if part.texture_frame is None else part.texture_frame @ start
    return replace(part, vertices=v, normals=n, triangles=f, texture_frame=frame)


def animate(w, scene, keyframes: list, moving: dict, roots: dict, camera_matrix,
            warn) -> None:
    """The animation of `w` (gltf._Writer): each moving object's root node (`roots`:
    top-level index -> node, its part written `unmoved`) takes M(clock_k) times its
    own TRS, and the camera's node follows the camera (`camera_matrix(scene)`)."""
    clocks = np.array([c for c, _ in keyframes], dtype=float)
    scenes = [s for _, s in keyframes]
    tracks = []   # (node, path, (N, k) values)
    for k, mats in moving.items():
        if k not in roots:   # it has no mesh (all cut away)
            continue
        node = w.doc["nodes"][roots[k]]
        own = _node_matrix(node)
        placed = np.stack([placement_matrix(m, w.scale) @ own for m in mats])
        for key in ("translation", "rotation", "scale"):
            node.pop(key, None)
        node_transform(node, placed[0])              # as it is at clock-from
        tracks += _tracks(roots[k], placed)
    cams = np.stack([camera_matrix(s) for s in scenes])
    if not np.allclose(cams, cams[0], atol=1e-9):
        index = next(i for i, n in enumerate(w.doc["nodes"]) if "camera" in n)
        tracks += _tracks(index, cams)
    if any(s.camera.angle != scene.camera.angle for s in scenes):
        warn("glTF cannot animate a camera's view angle: it stays as it is at clock-from",
             scene.camera.span)
    if any(len(s.lights) != len(scene.lights) or
           not all(same(a.location, b.location) for a, b in zip(s.lights, scene.lights))
           for s in scenes):
        warn("the lights move with the clock: the glTF animation leaves them as they are "
             "at clock-from", None)
    if tracks:
        _write(w, np.abs(clocks - clocks[0]), tracks)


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
    for path, values in (("translation", t), ("rotation", q), ("scale", s)):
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
