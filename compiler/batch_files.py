"""Which scenes a batch compiles, and the unique, stable output name of each.

Folders are walked without following symbolic links to folders (no loop can make the
walk endless, and each real file is visited once). A symbolic link to a scene file is
followed only when its target lies inside the folder being searched; a link pointing
outside it is skipped with a warning. A file named on the command line is compiled
whatever it is (its checks come when it is read). Hidden files and folders (`.name`)
are skipped: the batch keeps its own state in `DIR/.gencompile/`.

Output names mirror the scene's path relative to the folder searched (`a/x.yaml` ->
`a/x`, `c/a/x.yaml` -> `c/a/x`); a file named directly is its stem. Two scenes with one
name (from two searched folders) are refused rather than one overwriting the other.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

from .diagnostics import GenCompileError


@dataclass(frozen=True)
class Found:
    path: str        # as the user can read it (joined to what they gave)
    name: str        # output stem relative to --out, '/'-separated


def find_scenes(paths, warn=None) -> list:
    """Found scenes for `paths` (files and folders), in a stable order, each real file
    once, with unique output names; raises GenCompileError on a name collision."""
    warn = warn or (lambda message: None)
    found, seen = [], {}
    for p in paths:
        if os.path.isdir(p):
            entries = _walk(p, warn)
        else:
            entries = [(p, os.path.splitext(os.path.basename(p))[0] or os.path.basename(p))]
        for path, name in entries:
            ident = _identity(path)
            if ident in seen:     # one real file: keep the file itself over a link to it
                k = seen[ident]
                if os.path.islink(found[k].path) and not os.path.islink(path):
                    found[k] = Found(path, name)
                continue
            seen[ident] = len(found)
            found.append(Found(path, name))
    _refuse_collisions(found)
    return found


def _identity(path: str):
    try:
        st = os.stat(path)
        return (st.st_dev, st.st_ino)
    except OSError:
        return ("missing", os.path.abspath(path))


def _walk(root: str, warn) -> list:
    real_root = os.path.realpath(root)
    out = []
    for folder, dirs, files in os.walk(root, followlinks=False):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for f in sorted(files):
            if f.startswith(".") or not f.endswith(".yaml"):
                continue
            path = os.path.join(folder, f)
            if os.path.islink(path):
                target = os.path.realpath(path)
                if os.path.commonpath([target, real_root]) != real_root:
                    warn(f"skipping {path}: a symbolic link to {target}, outside {root}")
                    continue
            rel = os.path.relpath(path, root)[:-len(".yaml")]
            out.append((path, rel.replace(os.sep, "/")))
    return out


def _refuse_collisions(found) -> None:
    by_name: dict = {}
    for f in found:
        by_name.setdefault(f.name, []).append(f.path)
    for name, group in by_name.items():
        if len(group) > 1:
            raise GenCompileError(f"two scenes would write the same outputs '{name}.*': "
                                  f"{group[0]} and {group[1]} (batch them into separate "
                                  "--out folders, or rename one)")
