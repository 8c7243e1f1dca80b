"""Writing outputs atomically: readers see the old file or the new one, never half of one."""
from __future__ import annotations

import os


def write_atomic(path: str, data) -> None:
    """Write `data` (str or bytes) to `path` atomically.

    On Linux the bytes go to an unnamed file (O_TMPFILE) in the target folder, which is
    given a name only once complete, so a compile killed with SIGKILL part-way leaves
    no partial file at all; elsewhere a hidden temporary file is renamed into place.
    The one window left, a kill between naming the file and renaming it over `path`,
    leaves `.NAME.PID.tmp`: the next write of `path` removes those of dead processes.
    A file system's refusal (a folder in the way, no permission, a full disk) is a
    GenCompileError naming the path.
    """
    from .diagnostics import GenCompileError

    if os.path.isdir(path):
        raise GenCompileError(f"cannot write {path}: it is a folder")
    try:
        _write_atomic(path, data)
    except OSError as e:
        raise GenCompileError(f"cannot write {path}: {e.strerror or e}") from None


def _write_atomic(path: str, data) -> None:
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    remove_stale_temporaries(path)
    if hasattr(os, "O_TMPFILE"):
        try:
            fd = os.open(folder, os.O_TMPFILE | os.O_WRONLY, 0o666 & ~_umask())
        except OSError:   # a file system without O_TMPFILE
            fd = None
        if fd is not None:
            try:
                _write_all(fd, data)
                tmp = _temp_name(path)
                named = _name_unnamed(fd, tmp)
            finally:
                os.close(fd)
            if named:
                _replace(tmp, path)
                return
    import tempfile   # only without O_TMPFILE: importing it costs start-up time

    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.{os.getpid()}.",
                               suffix=".tmp", dir=folder)
    done = False
    try:
        os.chmod(tmp, 0o666 & ~_umask())   # mkstemp makes 0600; give the usual mode
        _write_all(fd, data, close=True)
        _replace(tmp, path)
        done = True
    finally:
        if not done:
            _unlink(tmp)


def remove_stale_temporaries(path: str) -> None:
    """Remove `.NAME.PID[.x].tmp` files beside `path` left by processes no longer alive."""
    folder, base = os.path.split(os.path.abspath(path))
    prefix = f".{base}."
    try:
        names = [n for n in os.listdir(folder) if n.startswith(prefix) and n.endswith(".tmp")]
    except OSError:
        return
    for n in names:
        pid = n[len(prefix):-len(".tmp")].split(".")[0]
        if pid.isdigit() and int(pid) != os.getpid() and not _alive(int(pid)):
            _unlink(os.path.join(folder, n))


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _name_unnamed(fd: int, name: str) -> bool:
    """Give the O_TMPFILE file `fd` a name: linkat(AT_EMPTY_PATH), else through /proc."""
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.linkat(fd, b"", -100, os.fsencode(name), 0x1000) == 0:  # AT_FDCWD, AT_EMPTY_PATH
            return True
    except (OSError, AttributeError):
        pass
    try:
        os.link(f"/proc/self/fd/{fd}", name)
        return True
    except OSError:
        return False


_PIECE = 1 << 20     # characters of a text encoded at a time (not a copy of all of it)


def _write_all(fd: int, data, close: bool = False) -> None:
    try:
        if isinstance(data, str):
            for i in range(0, len(data), _PIECE):
                _write_bytes(fd, data[i:i + _PIECE].encode("utf-8"))
        else:
            _write_bytes(fd, data)
        os.fsync(fd)
    finally:
        if close:
            os.close(fd)


def _write_bytes(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        view = view[n:]


def _temp_name(path: str) -> str:
    folder, base = os.path.split(os.path.abspath(path))
    return os.path.join(folder, f".{base}.{os.getpid()}.tmp")


def _replace(tmp: str, path: str) -> None:
    try:
        os.replace(tmp, path)
    except OSError:
        _unlink(tmp)
        raise


def _unlink(path: str) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
