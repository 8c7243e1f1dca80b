"""Running POV-Ray: a scene's SDL -> a PNG, with POV-Ray's own errors reported."""
from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import tempfile
from dataclasses import dataclass

from .diagnostics import RenderError
from .output import write_atomic

# name -> POV-Ray options; jitter is always off so that renders repeat exactly
QUALITY = {
    "draft": ["+Q5", "-A"],
    "normal": ["+Q9", "+A0.3", "+AM1"],
    "high": ["+Q11", "+A0.1", "+AM2", "+R3"],
}


@dataclass
class RenderCancelled(Exception):
    """The render was cancelled through its `cancel` event (its POV-Ray process ended)."""


@dataclass
class RenderResult:
    output: str
    seconds: float
    povray_version: str
    log: str
    data: bytes | None = None     # the PNG, when rendered with output None


def find_povray() -> str:
    """Path of the povray executable, or a RenderError naming the Debian package."""
    exe = os.environ.get("GENCOMPILE_POVRAY") or shutil.which("povray")
    if not exe:
        raise RenderError("POV-Ray is not installed or not on PATH "
                          "(Debian/Ubuntu: apt-get install povray)")
    return exe


def povray_version() -> str:
    """POV-Ray's version line, e.g. 'POV-Ray 3.7.0.10.unofficial'."""
    r = subprocess.run([find_povray(), "--version"], capture_output=True, text=True, timeout=60)
    for line in (r.stdout + r.stderr).splitlines():
        if line.startswith("POV-Ray"):
            return line.strip()
    return "POV-Ray (unknown version)"


def render_sdl(sdl: str, output: str | None, width: int = 320, height: int = 240,
               quality: str = "normal", extra_args=(), timeout: float = 3600,
               keep_sdl: str | None = None, cancel=None) -> RenderResult:
    """Render SDL text to the PNG `output`.

    POV-Ray only writes inside its working folder and the system's temporary folder by
    default, so it runs in a fresh temporary folder and the PNG is moved into place
    atomically afterwards (with `output` None it is returned in RenderResult.data).
    `cancel` (a threading.Event) set while POV-Ray runs kills its process group and
    raises RenderCancelled; nothing is written then. POV-Ray is killed if this process
    dies; a folder left by a killed render is removed by the next render.
    """
    import time

    exe = find_povray()
    if quality not in QUALITY:
        raise RenderError(f"unknown quality '{quality}' (one of {', '.join(QUALITY)})")
    remove_abandoned_work_folders()
    _load_prctl()
    work, lock_fd = _work_folder()
    try:
        scene = os.path.join(work, "scene.pov")
        with open(scene, "w", encoding="utf-8") as f:
            f.write(sdl)
        cmd = [exe, "+Iscene.pov", "+Oimage.png", f"+W{width}", f"+H{height}", "+FN", "-D",
               "-J", "-P", "+V"] + QUALITY[quality] + list(extra_args)
        t0 = time.perf_counter()
        returncode, log = _run(cmd, work, timeout, cancel)
        seconds = time.perf_counter() - t0
        image = os.path.join(work, "image.png")
        if returncode != 0 or not os.path.exists(image):
            raise RenderError(_povray_failure(log, returncode, keep_sdl, sdl))
        with open(image, "rb") as f:
            data = f.read()
        if output is not None:
            write_atomic(output, data)
        version = next((ln.strip() for ln in log.splitlines() if ln.startswith("POV-Ray")), "")
        return RenderResult(output=output, seconds=seconds, povray_version=version, log=log,
                            data=None if output is not None else data)
    finally:
        shutil.rmtree(work, ignore_errors=True)
        os.close(lock_fd)


WORK_PREFIX = "gencompile-render-"


_prctl = None


def _load_prctl():
    """libc's prctl, looked up in the parent: a child between fork and exec must not
    import anything (another thread may hold the import lock)."""
    global _prctl
    if _prctl is None:
        import ctypes
        try:
            _prctl = ctypes.CDLL(None, use_errno=True).prctl
        except (OSError, AttributeError):
            _prctl = False
    return _prctl


def die_with_parent() -> None:
    """In a child process: be killed (SIGKILL) when the process that started it dies,
    so a killed gencompile leaves no POV-Ray (or batch worker) running (Linux)."""
    prctl = _prctl if _prctl is not None else _load_prctl()
    if prctl:
        prctl(1, 9)         # PR_SET_PDEATHSIG, SIGKILL


def _work_folder() -> tuple:
    """A fresh temporary folder, and a descriptor holding an flock on its `.lock` file
    for as long as this render runs (so a sweeper can tell an abandoned folder)."""
    import fcntl

    work = tempfile.mkdtemp(prefix=WORK_PREFIX)
    fd = os.open(os.path.join(work, ".lock"), os.O_RDWR | os.O_CREAT, 0o600)
    fcntl.flock(fd, fcntl.LOCK_EX)
    return work, fd


def remove_abandoned_work_folders() -> None:
    """Remove the work folders of renders whose process was killed (SIGKILL cannot be
    cleaned up after): a folder whose lock nobody holds any more."""
    import fcntl
    import time

    base = tempfile.gettempdir()
    try:
        names = [n for n in os.listdir(base) if n.startswith(WORK_PREFIX)]
    except OSError:
        return
    for n in names:
        folder = os.path.join(base, n)
        try:
            fd = os.open(os.path.join(folder, ".lock"), os.O_RDWR)
        except OSError:
            continue            # being created right now, or not ours
        try:
            if time.time() - os.fstat(fd).st_mtime < 2:
                raise BlockingIOError   # just made: its render may not hold the lock yet
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)        # a render is running in it
            continue
        shutil.rmtree(folder, ignore_errors=True)
        os.close(fd)


def _run(cmd, work: str, timeout: float, cancel) -> tuple[int, str]:
    """Run POV-Ray in its own process group; (exit code, log). Ends the whole group on a
    timeout or when `cancel` is set."""
    import time

    p = subprocess.Popen(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         stdin=subprocess.DEVNULL, text=True, start_new_session=True,
                         preexec_fn=die_with_parent)
    deadline = time.monotonic() + timeout
    try:
        while True:
            try:
                out, err = p.communicate(timeout=0.05 if cancel is not None else timeout)
                return p.returncode, out + err
            except subprocess.TimeoutExpired:
                if cancel is not None and cancel.is_set():
                    raise RenderCancelled() from None
                if time.monotonic() >= deadline:
                    raise RenderError(f"POV-Ray did not finish within {timeout:.0f} s") from None
    finally:
        if p.poll() is None:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.communicate()


def _povray_failure(log: str, code: int, sdl_name: str | None, sdl: str) -> str:
    lines = log.splitlines()
    errs = [i for i, ln in enumerate(lines) if re.search(r"(Parse|Fatal|Render|Possible) Error|Error:", ln)]
    if errs:
        start = max(errs[0] - 3, 0)
        detail = "\n".join("    " + ln for ln in lines[start:errs[-1] + 2])
    else:
        detail = "\n".join("    " + ln for ln in lines[-12:])
    m = re.search(r"File '[^']*' line (\d+)", log)
    if m:
        sdl_lines = sdl.splitlines()
        n = int(m.group(1))
        if 1 <= n <= len(sdl_lines):
            detail += f"\n  SDL line {n}: {sdl_lines[n - 1].strip()[:200]}"
    where = f" (SDL kept at {sdl_name})" if sdl_name else " (keep the SDL with --keep-sdl FILE)"
    signal = f", killed by signal {-code}" if code < 0 else \
        (f", killed by signal {code - 128}" if code > 128 else "")
    return f"POV-Ray failed (exit code {code}{signal}){where}:\n{detail}"
