"""Writing outputs: atomically (temporary file in the same folder, then rename)."""
from __future__ import annotations

import os
import tempfile


def write_atomic(path: str, data) -> None:
    """Write `data` (str or bytes) to `path` so that readers see the old file or the new one.

    A crash or SIGKILL part-way leaves at most a hidden temporary file, never a
    truncated `path`.
    """
    if isinstance(data, str):
        data = data.encode("utf-8")
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    done = False
    try:
        os.chmod(tmp, 0o666 & ~_umask())   # mkstemp makes 0600; give the usual mode
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
        done = True
    finally:
        if not done:
            try:
                os.unlink(tmp)
            except OSError:
                pass


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
