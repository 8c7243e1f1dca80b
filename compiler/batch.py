"""`gencompile batch`: compile and render folders of scenes, in parallel, incrementally.

Work is a list of Tasks (scene x target). Each runs in a worker process: local
processes by default (`--jobs`), or the workers of a Dask distributed cluster
(`--scheduler tcp://HOST:PORT`). Outputs are cached by a content hash of everything
that decides them, and checked against the sha256 of every file the scene read
(gencompile.sources); a second run with nothing changed does no work.
"""
from __future__ import annotations

import glob
import hashlib
import json
import os
import shutil
import sys
import time
from dataclasses import dataclass, field

from . import __version__, sources

TARGET_EXT = {"pov": ".pov", "png": ".png", "glb": ".glb", "gltf": ".gltf", "obj": ".obj",
              "stl": ".stl", "3mf": ".3mf"}
CACHE_FILE = ".gencompile-cache.json"


@dataclass
class Task:
    scene: str               # path of the scene file
    name: str                # output stem (unique within the batch)
    target: str
    out_dir: str
    width: int = 320
    height: int = 240
    quality: str = "normal"
    params: dict = field(default_factory=dict)
    key: str = ""            # the content hash deciding the output

    @property
    def output(self) -> str:
        return os.path.join(self.out_dir, self.name + TARGET_EXT[self.target])


@dataclass
class Result:
    name: str
    target: str
    output: str
    status: str              # ok, cached, failed
    seconds: float = 0.0
    message: str = ""
    dependencies: list = field(default_factory=list)   # [path, sha256] of the files read
    psnr: float | None = None
    changed: bool = False


def find_scenes(paths) -> list:
    """Scene files from files and folders (searched recursively for *.yaml), sorted."""
    out = []
    for p in paths:
        if os.path.isdir(p):
            out.extend(sorted(glob.glob(os.path.join(p, "**", "*.yaml"), recursive=True)))
        else:
            out.append(p)
    seen, unique = set(), []
    for p in out:
        if os.path.abspath(p) not in seen:
            seen.add(os.path.abspath(p))
            unique.append(p)
    return unique


def _names(scenes) -> dict:
    """A unique output stem per scene: its file name, with its folder when names clash."""
    stems = {}
    for s in scenes:
        stems.setdefault(os.path.splitext(os.path.basename(s))[0], []).append(s)
    out = {}
    for stem, group in stems.items():
        for s in group:
            if len(group) == 1:
                out[s] = stem
            else:
                parent = os.path.basename(os.path.dirname(os.path.abspath(s)))
                out[s] = f"{parent}-{stem}"
    return out


def task_key(task: Task, povray_version: str) -> str:
    """sha256 of the scene's bytes, params, target options and tool versions."""
    h = hashlib.sha256()
    with open(task.scene, "rb") as f:
        h.update(f.read())
    decided = {"target": task.target, "params": task.params, "gencompile": __version__}
    if task.target == "png":
        decided.update(width=task.width, height=task.height, quality=task.quality,
                       povray=povray_version)
    h.update(json.dumps(decided, sort_keys=True).encode())
    return h.hexdigest()


def run_task(task: Task) -> Result:
    """Compile (and for png render) one task; a user error is a failed Result."""
    import gencompile
    from gencompile.diagnostics import GenCompileError, source_of
    from gencompile.povray import render_sdl

    t0 = time.perf_counter()
    try:
        if task.target == "png":
            compiled = gencompile.compile_result(task.scene, "pov", task.params)
            render_sdl(compiled.output, task.output, task.width, task.height, task.quality)
        else:
            compiled = gencompile.compile_to_file(task.scene, task.output, task.target,
                                                  task.params)
    except GenCompileError as e:
        return Result(task.name, task.target, task.output, "failed",
                      time.perf_counter() - t0, e.format(source_of(e.span)))
    return Result(task.name, task.target, task.output, "ok", time.perf_counter() - t0,
                  dependencies=[list(d) for d in compiled.dependencies])


class Progress:
    """A progress bar on a terminal; one line per finished task elsewhere (CI logs)."""

    def __init__(self, total: int, stream=sys.stderr):
        self.total, self.done, self.stream = total, 0, stream
        self.tty = stream.isatty()

    def step(self, r: Result):
        self.done += 1
        label = f"{r.name}.{r.target}: {r.status}"
        if self.tty:
            width = 30
            fill = int(width * self.done / max(self.total, 1))
            self.stream.write(f"\r[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} "
                              f"{label:<40}")
            if self.done == self.total:
                self.stream.write("\n")
        else:
            self.stream.write(f"[{self.done}/{self.total}] {label} ({r.seconds:.2f} s)\n")
        self.stream.flush()


def execute(tasks: list, jobs: int | None = None, scheduler: str | None = None,
            progress: Progress | None = None) -> list:
    """Run tasks on local processes, or on a Dask cluster when `scheduler` is given."""
    results = []
    for r in _finished(tasks, jobs, scheduler):
        results.append(r)
        if progress:
            progress.step(r)
    return results


def _finished(tasks: list, jobs, scheduler):
    """Results in the order the tasks finish."""
    if not tasks:
        return
    if scheduler:
        from distributed import Client, as_completed

        with Client(scheduler, timeout="30s") as client:
            for fut in as_completed(client.map(run_task, tasks, pure=False)):
                yield fut.result()
        return
    jobs = jobs or os.cpu_count() or 1
    if jobs == 1:
        yield from map(run_task, tasks)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed

    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for fut in as_completed([pool.submit(run_task, t) for t in tasks]):
            yield fut.result()


def plan(scenes, targets, out_dir, width, height, quality, params) -> list:
    names = _names(scenes)
    return [Task(s, names[s], t, out_dir, width, height, quality, dict(params))
            for s in scenes for t in targets]


def run_batch(paths, out_dir: str, targets=("pov", "png"), jobs: int | None = None,
              width: int = 320, height: int = 240, quality: str = "normal", params=None,
              scheduler: str | None = None, compare: str | None = None,
              threshold: float = 40.0, update_references: bool = False,
              progress: bool = True) -> list:
    """The whole batch: plan, skip what the cache says is current, run, compare, gallery."""
    from .povray import povray_version

    for t in targets:
        if t not in TARGET_EXT:
            from .diagnostics import GenCompileError, did_you_mean
            raise GenCompileError(f"unknown batch target '{t}'{did_you_mean(t, TARGET_EXT)}")
    scenes = find_scenes(paths)
    os.makedirs(out_dir, exist_ok=True)
    tasks = plan(scenes, targets, out_dir, width, height, quality, params or {})
    pv = povray_version() if "png" in targets else ""
    cache = _load_cache(out_dir)
    todo, results = [], []
    for t in tasks:
        t.key = task_key(t, pv)
        entry = cache.get(t.output)
        if entry and entry["key"] == t.key and os.path.exists(t.output) \
                and sources.current(entry.get("sources", [])):
            results.append(Result(t.name, t.target, t.output, "cached", entry.get("seconds", 0)))
        else:
            todo.append(t)
    bar = Progress(len(todo)) if progress and todo else None
    done = execute(todo, jobs, scheduler, bar)
    by_output = {t.output: t for t in todo}
    for r in done:
        if r.status == "ok":
            cache[r.output] = {"key": by_output[r.output].key, "seconds": r.seconds,
                               "sources": r.dependencies}
        else:
            cache.pop(r.output, None)
    results.extend(done)
    _save_cache(out_dir, cache)
    order = {(t.name, t.target): i for i, t in enumerate(tasks)}
    results.sort(key=lambda r: order[(r.name, r.target)])
    if compare:
        from .images import compare_to_reference
        for r in results:
            if r.target == "png" and r.status != "failed":
                ref = os.path.join(compare, os.path.basename(r.output))
                if update_references:
                    os.makedirs(compare, exist_ok=True)
                    shutil.copyfile(r.output, ref)
                    continue
                r.psnr, r.changed = compare_to_reference(
                    r.output, ref, threshold,
                    os.path.join(out_dir, r.name + ".diff.png"))
    from .gallery import write_gallery
    write_gallery(out_dir, results)
    return results


def summary(results) -> str:
    """The summary table: scene, target, seconds, status (and PSNR when compared)."""
    lines = [f"{'scene':<24} {'target':<7} {'seconds':>8}  status"]
    for r in results:
        status = r.status
        if r.psnr is not None:
            status += f", {'CHANGED' if r.changed else 'same'} (psnr {r.psnr:.1f} dB)"
        lines.append(f"{r.name:<24} {r.target:<7} {r.seconds:>8.2f}  {status}")
    failed = sum(r.status == "failed" for r in results)
    changed = sum(r.changed for r in results)
    cached = sum(r.status == "cached" for r in results)
    lines.append(f"{len(results)} outputs: {len(results) - failed - cached} made, {cached} "
                 f"cached, {failed} failed, {changed} changed")
    return "\n".join(lines)


def _load_cache(out_dir) -> dict:
    try:
        with open(os.path.join(out_dir, CACHE_FILE)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def _save_cache(out_dir, cache) -> None:
    from .output import write_atomic
    write_atomic(os.path.join(out_dir, CACHE_FILE), json.dumps(cache, indent=1, sort_keys=True))
