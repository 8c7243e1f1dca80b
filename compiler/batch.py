"""`gencompile batch`: compile and render folders of scenes, in parallel, incrementally.

Work is a list of Tasks (scene x target). Each runs in a worker process: local
processes by default (`--jobs`), or the workers of a Dask distributed cluster
(`--scheduler tcp://HOST:PORT`). Outputs are cached by a content hash of everything
that decides them; a second run with nothing changed does no work.
"""
from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from dataclasses import dataclass, field

from . import __version__

TARGET_EXT = {"pov": ".pov", "png": ".png", "glb": ".glb", "gltf": ".gltf", "obj": ".obj",
              "stl": ".stl", "3mf": ".3mf"}


@dataclass
class Task:
    scene: str               # path of the scene file, as the user gave it (for messages)
    name: str                # output stem relative to out_dir, unique within the batch
    target: str
    out_dir: str
    width: int = 320
    height: int = 240
    quality: str = "normal"
    params: dict = field(default_factory=dict)
    key: str = ""            # the content hash deciding the output
    source: bytes = b""      # the scene's bytes: workers never open files of the client
    limits: object = None    # gencompile.Limits for the compile (None: the defaults)

    @property
    def output(self) -> str:
        return os.path.join(self.out_dir, self.output_name)

    @property
    def output_name(self) -> str:
        return self.name + TARGET_EXT[self.target]


@dataclass
class Result:
    name: str
    target: str
    output: str
    status: str              # ok, cached, failed
    seconds: float = 0.0
    message: str = ""
    psnr: float | None = None
    changed: bool = False
    internal: bool = False   # failed by a bug in gencompile, not by the scene
    dependencies: list = field(default_factory=list)   # [(path, sha256)] the scene read
    files: dict = field(default_factory=dict, repr=False)   # name in out_dir -> bytes


def find_scenes(paths) -> list:
    """Scene paths from files and folders (see batch_files for the rules)."""
    from .batch_files import find_scenes as found
    return [f.path for f in found(paths)]


def task_key(task: Task, povray_version: str) -> str:
    """sha256 of the scene's bytes, params, target options and tool versions (the other
    files a scene reads are checked by their hashes in the cache record)."""
    h = hashlib.sha256()
    h.update(task.source)
    decided = {"target": task.target, "params": task.params, "gencompile": __version__}
    if task.target == "png":
        decided.update(width=task.width, height=task.height, quality=task.quality,
                       povray=povray_version)
    h.update(json.dumps(decided, sort_keys=True).encode())
    return h.hexdigest()


def run_task(task: Task) -> Result:
    """Compile (and for png render) one task from its bytes, on whatever machine runs
    it; the outputs come back in Result.files. A user error is a failed Result, and so
    is a bug (reported as one), so one scene never stops the batch."""
    import traceback

    import gencompile
    from gencompile.diagnostics import GenCompileError
    from gencompile.sources import Sources

    t0 = time.perf_counter()
    folder = os.path.dirname(task.output_name)
    try:
        # the scene from its bytes; the files it refers to (meshes, fonts, images) are
        # read where the task runs, and listed with their hashes for the cache
        from gencompile.limits import Limits
        limits = task.limits or Limits()
        doc = Sources(task.scene, limits, scene_bytes=task.source).scene()
        if task.target == "png":
            from gencompile.povray import render_sdl
            compiled = gencompile.compile_result(doc, "pov", task.params, limits)
            files = {task.output_name: render_sdl(compiled.output, None, task.width,
                                                  task.height, task.quality).data}
        else:
            stem = os.path.basename(task.name)
            compiled = gencompile.compile_result(doc, task.target, task.params, limits,
                                                 options={"stem": stem})
            out = compiled.output
            if isinstance(out, dict):
                files = {_join(folder, n): data for n, data in out.items()}
            else:
                files = {task.output_name: out.encode("utf-8") if isinstance(out, str) else out}
    except GenCompileError as e:
        return Result(task.name, task.target, task.output, "failed", time.perf_counter() - t0,
                      e.format(task.source.decode("utf-8", "replace")))
    except Exception:  # a bug in gencompile: reported for this scene, the batch goes on
        return Result(task.name, task.target, task.output, "failed", time.perf_counter() - t0,
                      f"{task.scene}: internal error ({task.target}): this is a bug in "
                      f"gencompile, please report it\n{traceback.format_exc()}", internal=True)
    return Result(task.name, task.target, task.output, "ok", time.perf_counter() - t0,
                  files=files, dependencies=[list(d) for d in compiled.dependencies[1:]])


def _join(folder: str, name: str) -> str:
    return f"{folder}/{name}" if folder else name


class Progress:
    """A progress bar on a terminal; one line per finished task elsewhere (CI logs)."""

    def __init__(self, total: int, stream=sys.stderr):
        self.total, self.done, self.stream = total, 0, stream
        self.tty = stream.isatty()

    def step(self, r: Result):
        from .text import visible

        self.done += 1
        label = visible(f"{r.name}.{r.target}: {r.status}")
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
            progress: Progress | None = None, on_result=None) -> list:
    """Run tasks on local processes, or on a Dask cluster when `scheduler` is given;
    `on_result(task, result)` is called in this process as each one finishes."""
    results = []
    for task, r in _finished(tasks, jobs, scheduler):
        if on_result:
            on_result(task, r)
        r.files = {}
        results.append(r)
        if progress:
            progress.step(r)
    return results


def _lost(task: Task, why: str) -> Result:
    return Result(task.name, task.target, task.output, "failed", 0.0,
                  f"{task.scene}: {task.target}: {why}", internal=True)


def _finished(tasks: list, jobs, scheduler):
    """(task, result) pairs in the order the tasks finish."""
    if not tasks:
        return
    if scheduler:
        from .cluster import client as dask_client, require_dask
        as_completed = require_dask().as_completed
        with dask_client(scheduler) as client:
            futures = client.map(run_task, tasks, pure=False)
            by_future = dict(zip(futures, tasks))
            for fut in as_completed(futures):
                try:
                    yield by_future[fut], fut.result()
                except Exception as e:   # a worker died or could not run the task
                    yield by_future[fut], _lost(by_future[fut], f"the Dask worker failed: {e!r}")
        return
    jobs = jobs or os.cpu_count() or 1
    if jobs == 1:
        for t in tasks:
            yield t, run_task(t)
        return
    yield from _pooled(tasks, jobs)


def _pooled(tasks: list, jobs: int):
    """Local worker processes that die with this one. A worker that crashes (a signal,
    the kernel's OOM killer) breaks the pool: what it took down is run again, each task
    alone, so only the task that crashes is reported lost."""
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    from .povray import _load_prctl, die_with_parent

    _load_prctl()
    rounds = [(tasks, jobs)]
    while rounds:
        todo, workers = rounds.pop(0)
        broken = []
        with ProcessPoolExecutor(max_workers=workers, initializer=die_with_parent) as pool:
            futures = {pool.submit(run_task, t): t for t in todo}
            for fut in as_completed(futures):
                try:
                    yield futures[fut], fut.result()
                except BrokenProcessPool:
                    broken.append(futures[fut])
        if broken and workers == 1 and len(todo) == 1:
            yield broken[0], _lost(broken[0], "the worker process died (killed by a signal, "
                                   "or out of memory)")
        else:
            rounds.extend(([t], 1) for t in broken)


def plan(scenes, targets, out_dir, width, height, quality, params) -> list:
    """Tasks for found scenes (batch_files.Found) x targets."""
    return [Task(s.path, s.name, t, out_dir, width, height, quality, dict(params))
            for s in scenes for t in targets]


def _read_sources(tasks: list) -> dict:
    """Read every scene once (bounded, regular files only); a scene that cannot be read
    is a failed Result for each of its tasks."""
    from .diagnostics import GenCompileError
    from .loader import read_scene_bytes

    failures, cache = {}, {}
    for t in tasks:
        if t.scene not in cache:
            try:
                cache[t.scene] = read_scene_bytes(t.scene)
            except GenCompileError as e:
                cache[t.scene] = e
        got = cache[t.scene]
        if isinstance(got, Exception):
            failures[id(t)] = Result(t.name, t.target, t.output, "failed", 0.0, got.format())
        else:
            t.source = got
    return failures


def _warn(message: str) -> None:
    from .text import visible
    print(f"gencompile: warning: {visible(message)}", file=sys.stderr)


def run_batch(paths, out_dir: str, targets=("pov", "png"), jobs: int | None = None,
              width: int = 320, height: int = 240, quality: str = "normal", params=None,
              scheduler: str | None = None, compare: str | None = None,
              threshold: float = 40.0, update_references: bool = False,
              progress: bool = True) -> list:
    """The whole batch: plan, skip what the cache says is current, run, compare, gallery.

    The output folder is locked for the whole run (a second batch on it waits); each
    output is written, then recorded, as soon as its task finishes.
    """
    from .batch_cache import Cache, FolderLock
    from .batch_files import find_scenes as found_scenes
    from .povray import povray_version

    if not targets:
        from .diagnostics import GenCompileError
        raise GenCompileError(f"--targets names no target (targets: {', '.join(TARGET_EXT)})")
    for t in targets:
        if t not in TARGET_EXT:
            from .diagnostics import GenCompileError, did_you_mean
            raise GenCompileError(f"unknown batch target '{t}'{did_you_mean(t, TARGET_EXT)}")
    if scheduler:
        from .cluster import require_dask
        require_dask()
    scenes = found_scenes(paths, _warn)
    tasks = plan(scenes, targets, out_dir, width, height, quality, params or {})
    with FolderLock(out_dir, lambda: _warn(f"waiting for another batch writing {out_dir}")):
        return _locked_batch(tasks, out_dir, targets, jobs, scheduler, compare, threshold,
                             update_references, progress, Cache(out_dir, _warn),
                             povray_version() if "png" in targets else "")


def _locked_batch(tasks, out_dir, targets, jobs, scheduler, compare, threshold,
                  update_references, progress, cache, pv) -> list:
    from .diagnostics import GenCompileError
    from .output import write_atomic

    failed_reads = _read_sources(tasks)
    todo, results = [], []
    for t in tasks:
        if id(t) in failed_reads:
            results.append(failed_reads[id(t)])
            cache.forget(t.output_name)
            continue
        t.key = task_key(t, pv)
        entry = cache.current(t.output_name, t.key)
        if entry:
            results.append(Result(t.name, t.target, t.output, "cached", entry.get("seconds", 0)))
        else:
            cache.forget(t.output_name)      # stale from here on, whatever happens next
            todo.append(t)

    def store(task: Task, r: Result) -> None:
        if r.status != "ok":
            return
        try:
            for rel, data in r.files.items():
                write_atomic(os.path.join(out_dir, rel), data)
            cache.record(task.output_name, task.key, r.files, seconds=r.seconds,
                         name=task.name, target=task.target, dependencies=r.dependencies)
        except GenCompileError as e:       # a full disk, a folder in the way
            r.status, r.message = "failed", e.format()

    bar = Progress(len(todo)) if progress and todo else None
    results.extend(execute(todo, jobs, scheduler, bar, store))
    order = {(t.name, t.target): i for i, t in enumerate(tasks)}
    results.sort(key=lambda r: order[(r.name, r.target)])
    if compare:
        _compare(results, out_dir, compare, threshold, update_references)
    from .gallery import write_gallery
    write_gallery(out_dir, results, cache.all())
    return results


def _compare(results, out_dir, compare, threshold, update_references) -> None:
    from .batch_cache import state_dir
    from .images import compare_to_reference
    from .output import write_atomic

    for r in results:
        if r.target == "png" and r.status != "failed":
            ref = os.path.join(compare, r.name + ".png")
            if update_references:
                with open(r.output, "rb") as f:
                    write_atomic(ref, f.read())
                continue
            r.psnr, r.changed = compare_to_reference(
                r.output, ref, threshold, os.path.join(state_dir(out_dir), "diffs", r.name + ".png"))


def summary(results) -> str:
    """The summary table: scene, target, seconds, status (and PSNR when compared)."""
    from .text import visible

    lines = [f"{'scene':<24} {'target':<7} {'seconds':>8}  status"]
    for r in results:
        status = r.status
        if r.psnr is not None:
            status += f", {'CHANGED' if r.changed else 'same'} (psnr {r.psnr:.1f} dB)"
        lines.append(f"{visible(r.name):<24} {r.target:<7} {r.seconds:>8.2f}  {status}")
    failed = sum(r.status == "failed" for r in results)
    changed = sum(r.changed for r in results)
    cached = sum(r.status == "cached" for r in results)
    lines.append(f"{len(results)} outputs: {len(results) - failed - cached} made, {cached} "
                 f"cached, {failed} failed, {changed} changed")
    return "\n".join(lines)
