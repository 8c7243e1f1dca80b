"""Reading a 3MF file's triangles (the core specification: objects with meshes or
components, build items with transforms), with the zip's and the XML's sizes bounded.

trimesh's own 3MF reader needs networkx and lxml, and importing networkx makes every
trimesh import slower; this is the part of 3MF a solid needs."""
from __future__ import annotations

import io
import zipfile
import xml.etree.ElementTree as ET

import numpy as np

MAX_MODEL_BYTES = 256 * 1024 * 1024   # the model XML unpacked
MAX_DEPTH = 32                        # components within components


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _matrix(attr: str | None) -> np.ndarray:
    """3MF's "m00 m01 m02 m10 ... m32" (row vectors: p' = [p 1] M) as a 4x4 for columns."""
    m = np.eye(4)
    if attr:
        v = np.array(attr.split(), dtype=float).reshape(4, 3)
        m[:3, :3] = v[:3].T
        m[:3, 3] = v[3]
    return m


def read_3mf(data: bytes) -> tuple:
    """(vertices (V, 3), triangles (T, 3)) of every build item of a 3MF file, placed."""
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        names = [n for n in z.namelist() if n.lower().endswith(".model")]
        name = next((n for n in names if n.lower() == "3d/3dmodel.model"), names[0])
        if z.getinfo(name).file_size > MAX_MODEL_BYTES:
            raise ValueError("the model is too large")
        root = ET.fromstring(z.read(name))
    objects = {}
    for el in root.iter():
        if _local(el.tag) == "object":
            objects[el.get("id")] = el
    verts, tris, count = [], [], [0]

    def place(obj_id, m, depth):
        if depth > MAX_DEPTH or obj_id not in objects:
            raise ValueError("a component refers to no object, or nests too deep")
        for child in objects[obj_id]:
            kind = _local(child.tag)
            if kind == "mesh":
                v = np.array([[float(p.get(k)) for k in "xyz"] for p in child.iter()
                              if _local(p.tag) == "vertex"]).reshape(-1, 3)
                t = np.array([[int(p.get(k)) for k in ("v1", "v2", "v3")] for p in child.iter()
                              if _local(p.tag) == "triangle"], dtype=np.int64).reshape(-1, 3)
                if len(t) and (t.min() < 0 or t.max() >= len(v)):
                    raise ValueError("a triangle refers to no vertex")
                verts.append(v @ m[:3, :3].T + m[:3, 3])
                tris.append(t + count[0])
                count[0] += len(v)
            elif kind == "components":
                for c in child:
                    if _local(c.tag) == "component":
                        place(c.get("objectid"), m @ _matrix(c.get("transform")), depth + 1)

    for item in root.iter():
        if _local(item.tag) == "item":
            place(item.get("objectid"), _matrix(item.get("transform")), 0)
    if not tris:
        raise ValueError("no build item has triangles")
    return np.concatenate(verts), np.concatenate(tris)
