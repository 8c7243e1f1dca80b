"""Every file a scene reads, read in one place.

A `Sources` belongs to one scene file. It keeps every path inside the scene's folder
tree (no `..` out of it, no symlink out of it), enforces the size limit on each file,
holds one Document per YAML file so that a diagnostic names the file it is in, and
lists the files read with their sha256 (`dependencies()`), which the batch cache checks.
The scene file is the first dependency; the language's file references (imports, mesh
and font files: issues 11 and 12) read through `read()` and `document()`. (The batch
cache does not use the list yet: its workers compile from the scene's bytes alone, and
will need the bytes of each dependency once a scene can refer to other files.)
"""
from __future__ import annotations

import hashlib
import os

from .diagnostics import LoadError, Span
from .limits import Limits
from .loader import Document, load_bytes, read_scene_bytes


class Sources:
    """The files of one scene, confined to the folder tree of `scene_path`."""

    def __init__(self, scene_path: str, limits: Limits = Limits(), scene_bytes: bytes | None = None):
        """`scene_bytes`: the scene file's bytes when the caller read them already (a
        batch worker gets them with its task); other files are read from disk."""
        self.scene_path = scene_path
        self.scene_bytes = scene_bytes
        self.root = os.path.realpath(os.path.dirname(os.path.abspath(scene_path)))
        self.limits = limits
        self._documents: dict = {}     # real path -> Document
        self._hashes: dict = {}        # real path -> sha256 of the bytes read, in read order

    def scene(self) -> Document:
        """The scene file's Document."""
        return self._document(self.scene_path, self.scene_path, None)

    def resolve(self, name: str, relative_to: str | None = None, span: Span | None = None) -> str:
        """The real path of `name` (relative to the folder of `relative_to`, by default the
        scene's), refused with an error at `span` when it leaves the scene's folder tree."""
        base = os.path.dirname(os.path.abspath(relative_to or self.scene_path))
        real = os.path.realpath(os.path.join(base, name))
        roots = [self.root] + [os.path.realpath(p) for p in self.limits.include_paths]
        if not os.path.exists(real) and not os.path.isabs(name):
            for folder in roots[1:]:       # --include-path folders, in order
                there = os.path.realpath(os.path.join(folder, name))
                if os.path.exists(there):
                    real = there
                    break
        if not any(os.path.commonpath([real, r]) == r for r in roots):
            where = "its own folder tree" + \
                (" and the --include-path folders" if roots[1:] else "")
            raise LoadError(f"'{name}' is outside the scene's folder; a scene reads only "
                            f"files in {where}", span)
        return real

    def read(self, name: str, relative_to: str | None = None, span: Span | None = None,
             max_bytes: int | None = None) -> bytes:
        """The bytes of file `name`, checked for place and size, recorded as a dependency."""
        return self._read(self.resolve(name, relative_to, span), name, span, max_bytes)

    def document(self, name: str, relative_to: str | None = None,
                 span: Span | None = None, importer: str | None = None) -> Document:
        """The YAML file `name` as a Document (read once per file); its diagnostics name
        it as seen from the scene (`importer`: the shown name of the file naming it)."""
        real = self.resolve(name, relative_to, span)
        shown = name
        if importer is not None and not os.path.isabs(name):
            shown = os.path.normpath(os.path.join(os.path.dirname(importer), name))
            if os.path.exists(real) and (not os.path.exists(shown)
                                         or os.path.realpath(shown) != real):
                shown = real            # found on an --include-path
        return self._document(real, shown, span)

    def dependencies(self) -> list:
        """[(path, sha256)] of every file read so far, the scene file first."""
        return list(self._hashes.items())

    def _document(self, path: str, shown: str, span) -> Document:
        real = os.path.realpath(path)
        if real not in self._documents:
            self._documents[real] = load_bytes(
                self._read(real, shown, span, None), shown, max_values=self.limits.max_values,
                max_alias_values=self.limits.max_alias_values)
            self._documents[real].sources = self
            self._documents[real].real_path = real
        return self._documents[real]

    def _read(self, real: str, shown: str, span, max_bytes) -> bytes:
        """The file's bytes through the loader's bounded read of regular files (errors name
        the file as the user wrote it; at `span` for a file the scene refers to)."""
        limit = self.limits.max_file_bytes if max_bytes is None else max_bytes
        scene_file = shown == self.scene_path
        if scene_file and self.scene_bytes is not None:
            self._hashes[real] = hashlib.sha256(self.scene_bytes).hexdigest()
            return self.scene_bytes
        try:
            raw = read_scene_bytes(shown if scene_file else real, limit)
        except LoadError as e:
            if scene_file:
                raise
            raise LoadError(f"{shown}: {e.message}", span or e.span) from None
        self._hashes[real] = hashlib.sha256(raw).hexdigest()
        return raw


def current(dependencies) -> bool:
    """Whether every (path, sha256) still holds those bytes (for a cache entry)."""
    for path, digest in dependencies:
        try:
            with open(path, "rb") as f:
                if hashlib.sha256(f.read()).hexdigest() != digest:
                    return False
        except OSError:
            return False
    return True
