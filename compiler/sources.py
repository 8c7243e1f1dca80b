"""Every file a scene reads, read in one place.

A `Sources` belongs to one scene file. It keeps every path inside the scene's folder
tree (no `..` out of it, no symlink out of it), enforces the size limit on each file,
holds one Document per YAML file so that a diagnostic names the file it is in, and
lists the files read with their sha256 (`dependencies()`), which the batch cache checks.
The scene file is the first dependency; the language's file references (a `file` field
of a kind: mesh, height_field and font files; imports) read through `read()` (or
`read_library()` for a font among POV-Ray's) and `document()`. The batch cache keeps
the list in each record and redoes an output when any of those files changed.
`watch_list()` is the wider set the preview follows: every path the scene read or looked
for (a missing file, the --include-path and font folders searched), as first seen.
"""
from __future__ import annotations

import os
from dataclasses import field

from .diagnostics import LoadError, Span
from .lazy_classes import record
from .limits import Limits
from .loader import Document, load_bytes, read_scene_bytes


@record(frozen=True, eq=False)
class SourceFile:
    """A file a scene refers to, read once in expansion: the name as written, its real
    path and its bytes."""

    name: str
    path: str
    data: bytes = field(repr=False)

    @property
    def sha256(self) -> str:
        return _sha256(self.data)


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
        self._hashes: dict = {}        # real path -> the bytes read (their sha256 once asked)
        self._files: dict = {}         # (real path, name) -> SourceFile
        self._looked: dict = {}        # path as named -> file_state() before any read of it

    def scene(self) -> Document:
        """The scene file's Document."""
        self._look(os.path.abspath(self.scene_path))
        return self._document(self.scene_path, self.scene_path, None)

    def resolve(self, name: str, relative_to: str | None = None, span: Span | None = None) -> str:
        """The real path of `name` (relative to the folder of `relative_to`, by default the
        scene's), refused with an error at `span` when it leaves the scene's folder tree."""
        base = os.path.dirname(os.path.abspath(relative_to or self.scene_path))
        here = os.path.join(base, name)
        real = os.path.realpath(here)
        looked = [(here, real)]            # the places that would change what `name` is
        roots = [self.root] + [os.path.realpath(p) for p in self.limits.include_paths]
        if not os.path.exists(real) and not os.path.isabs(name):
            for folder in roots[1:]:       # --include-path folders, in order
                there = os.path.join(folder, name)
                looked.append((there, os.path.realpath(there)))
                if os.path.exists(looked[-1][1]):
                    real = looked[-1][1]
                    break
        if not _inside(real, roots):
            where = "its own folder tree" + \
                (" and the --include-path folders" if roots[1:] else "")
            raise LoadError(f"'{name}' is outside the scene's folder; a scene reads only "
                            f"files in {where}", span)
        for path, resolved in looked:
            path = os.path.normpath(path)
            if path not in self._looked and _inside(resolved, roots):
                self._looked[path] = file_state(path)
        return real

    def read(self, name: str, relative_to: str | None = None, span: Span | None = None,
             max_bytes: int | None = None) -> bytes:
        """The bytes of file `name`, checked for place and size, recorded as a dependency."""
        return self._read(self.resolve(name, relative_to, span), name, span, max_bytes)

    def file(self, name: str, relative_to: str | None = None,
             span: Span | None = None) -> SourceFile:
        """`read()` as a SourceFile (name as written, real path, bytes)."""
        real = self.resolve(name, relative_to, span)
        return self._file(real, name, span)

    def read_library(self, name: str, folders, span: Span | None = None) -> SourceFile:
        """The file called `name` (a bare file name) in one of the given library folders
        (POV-Ray's fonts), as a SourceFile recorded as a dependency."""
        if name == os.path.basename(name) and name not in (".", ".."):
            # a file of that name in the scene's folder would be read instead
            self._look(os.path.join(self.root, name))
            for folder in folders:      # the library's own files (POV-Ray's are symlinks)
                path = os.path.join(folder, name)
                self._look(os.path.abspath(path))
                if os.path.isfile(path):
                    return self._file(path, name, span)
        raise LoadError(f"'{name}' is not in the scene's folder nor in "
                        f"{', '.join(folders)}", span)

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
        """[(path, sha256)] of every file read so far, the scene file first (each file's
        bytes are hashed on the first ask, so a compile nobody asks pays nothing)."""
        for path, read in self._hashes.items():
            if isinstance(read, bytes):
                self._hashes[path] = _sha256(read)
        return list(self._hashes.items())

    def watch_list(self) -> dict:
        """{path: file_state(path)} of every path read or looked for so far (missing files
        too, as None), each as it was before the scene first read it: the preview
        rebuilds when any of them changes. Paths are as named, not resolved, so a
        symlink pointed elsewhere counts as a change."""
        return dict(self._looked)

    def _look(self, path: str) -> None:
        if path not in self._looked:      # the first state: taken before the first read
            self._looked[path] = file_state(path)

    def _file(self, real: str, name: str, span) -> SourceFile:
        key = (real, name)
        if key not in self._files:        # read once, however many objects refer to it
            self._files[key] = SourceFile(name, real, self._read(real, name, span, None))
        return self._files[key]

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
            self._hashes[real] = self.scene_bytes
            return self.scene_bytes
        try:
            raw = read_scene_bytes(shown if scene_file else real, limit)
        except LoadError as e:
            if scene_file:
                raise
            # named as the user wrote it, not by a real path of this machine
            raise LoadError(e.message.replace(real, shown), span or e.span) from None
        self._hashes[real] = raw
        return raw


def _sha256(data: bytes) -> str:
    import hashlib      # OpenSSL's: a few ms of a small scene's start-up, when nobody asks
    return hashlib.sha256(data).hexdigest()


def _inside(real: str, roots) -> bool:
    return any(os.path.commonpath([real, r]) == r for r in roots)


def file_state(path: str):
    """(mtime_ns, size, inode) of the file at `path` (following symlinks), None when
    there is none: what the preview compares to see a save."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_mtime_ns, st.st_size, st.st_ino


def current(dependencies) -> bool:
    """Whether every (path, sha256) still holds those bytes (for a cache entry)."""
    for path, digest in dependencies:
        try:
            with open(path, "rb") as f:
                if _sha256(f.read()) != digest:
                    return False
        except OSError:
            return False
    return True
