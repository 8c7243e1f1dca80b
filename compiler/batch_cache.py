"""A batch folder's state: the lock, and one cache record per output.

`DIR/.gencompile/lock` is held (`fcntl.flock`) for a whole batch, so two batches on one
`--out` run one after the other instead of losing each other's records. Each output
has its own record `DIR/.gencompile/cache/<hash>.json`, written atomically right after
the output itself, holding the key that decided it and the sha256 of every file it
wrote, and the sha256 of every other file the scene read (meshes, fonts, images:
`dependencies`). An output counts as cached only when its record's key matches, its files
still have those hashes and so does every dependency, so a run killed at any moment (before or after an output, or
between it and its record) can never make a later run trust a file it did not record.
A record that cannot be read is a warning and counts as missing.
"""
from __future__ import annotations

import hashlib
import json
import os

from .output import write_atomic

STATE_DIR = ".gencompile"


def state_dir(out_dir: str) -> str:
    return os.path.join(out_dir, STATE_DIR)


class FolderLock:
    """An exclusive flock on DIR/.gencompile/lock (released when the process dies)."""

    def __init__(self, out_dir: str, wait_message=None):
        self.path = os.path.join(state_dir(out_dir), "lock")
        self.wait_message = wait_message
        self.fd = None

    def __enter__(self):
        import fcntl

        from .diagnostics import GenCompileError

        try:
            os.makedirs(os.path.dirname(self.path), exist_ok=True)
            self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as e:
            raise GenCompileError(f"cannot use {self.path} to lock the output folder: "
                                  f"{e.strerror or e}") from None
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if self.wait_message:
                self.wait_message()
            fcntl.flock(self.fd, fcntl.LOCK_EX)
        return self

    def __exit__(self, *exc):
        os.close(self.fd)      # closing the descriptor releases the lock
        self.fd = None


def file_hash(path: str) -> str | None:
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError:
        return None
    return h.hexdigest()


class Cache:
    """The per-output records of one batch folder."""

    def __init__(self, out_dir: str, warn=None):
        self.out_dir = out_dir
        self.folder = os.path.join(state_dir(out_dir), "cache")
        self.warn = warn or (lambda message: None)

    def _record_path(self, output_name: str) -> str:
        digest = hashlib.sha256(output_name.encode("utf-8", "surrogateescape")).hexdigest()
        return os.path.join(self.folder, digest[:40] + ".json")

    def get(self, output_name: str) -> dict | None:
        """The record of an output (its name relative to DIR), or None."""
        path = self._record_path(output_name)
        try:
            with open(path, encoding="utf-8") as f:
                record = json.load(f)
            if not isinstance(record, dict) or record.get("output") != output_name:
                raise ValueError("not a record of this output")
            return record
        except FileNotFoundError:
            return None
        except (OSError, ValueError, UnicodeDecodeError) as e:
            self.warn(f"ignoring the unreadable cache record {path} ({e}); the output is redone")
            return None

    def current(self, output_name: str, key: str) -> dict | None:
        """The record when it says `key` and every file it lists is still what it wrote."""
        record = self.get(output_name)
        if record is None or record.get("key") != key:
            return None
        files = record.get("files")
        if not isinstance(files, dict) or not files:
            return None
        for rel, digest in files.items():
            if file_hash(os.path.join(self.out_dir, rel)) != digest:
                return None
        from .sources import current
        deps = record.get("dependencies", [])
        if not isinstance(deps, list) or not all(
                isinstance(d, list) and len(d) == 2 and all(isinstance(x, str) for x in d)
                for d in deps) or not current(deps):
            return None
        return record

    def forget(self, output_name: str) -> None:
        try:
            os.unlink(self._record_path(output_name))
        except FileNotFoundError:
            pass

    def record(self, output_name: str, key: str, files: dict, **extra) -> None:
        """Record an output after its files (name -> bytes) were written."""
        record = {"output": output_name, "key": key,
                  "files": {rel: hashlib.sha256(data).hexdigest() for rel, data in files.items()},
                  **extra}
        write_atomic(self._record_path(output_name), json.dumps(record, sort_keys=True) + "\n")

    def all(self) -> list:
        """Every readable record whose files are still in place (for the gallery)."""
        out = []
        try:
            names = sorted(os.listdir(self.folder))
        except OSError:
            return out
        for n in names:
            if not n.endswith(".json"):
                continue
            try:
                with open(os.path.join(self.folder, n), encoding="utf-8") as f:
                    record = json.load(f)
            except (OSError, ValueError, UnicodeDecodeError):
                continue
            if isinstance(record, dict) and isinstance(record.get("files"), dict) and all(
                    os.path.isfile(os.path.join(self.out_dir, rel)) for rel in record["files"]):
                out.append(record)
        return out
