"""Writing outputs atomically: readers see the old file or the new one, never half of one."""
from __future__ import annotations

import os


def write_atomic(path: str, data) -> None:
    """Write `data` (str or bytes) to `path` atomically.

    On Linux the bytes go to an unnamed file (O_TMPFILE) in the target folder, which is
    given a name only once complete, so a compile killed with SIGKILL part-way leaves
    no partial file at all; elsewhere a hidden temporary file is renamed into place.
    """
    if isinstance(data, str):
        data = data.encode("utf-8")
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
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

    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    done = False
    try:
        os.chmod(tmp, 0o666 & ~_umask())   # mkstemp makes 0600; give the usual mode
        _write_all(fd, data, close=True)
        _replace(tmp, path)
        done = True
    finally:
        if not done:
            _unlink(tmp)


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


def _write_all(fd: int, data: bytes, close: bool = False) -> None:
    view = memoryview(data)
    try:
        while view:
            n = os.write(fd, view)
            view = view[n:]
        os.fsync(fd)
    finally:
        if close:
            os.close(fd)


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
