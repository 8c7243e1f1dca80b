"""glTF 2.0 as JSON text (.gltf) with its buffer embedded; the writer is gltf.py."""
from __future__ import annotations

from .gltf import SUPPORTS, emit_gltf as emit  # noqa: F401  (the backend's emit)

NAME = "gltf"
EXTENSIONS = (".gltf",)
DESCRIPTION = "glTF 2.0 JSON with an embedded buffer (same content as glb)"
