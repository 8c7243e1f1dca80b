"""The process's memory allocator, tuned for compiling one big scene.

A million-object file makes and frees arrays and strings of tens of megabytes, stage after
stage. glibc's malloc gives each such block its own mmap and unmaps it when freed, so the
next stage's block is fresh memory again, faulted in page by page: about a third of that
compile's CPU time went to the kernel. `keep_freed_memory` makes malloc serve big blocks
from its heap and keep freed memory for reuse instead (peak memory grows by about the
largest freed block). A process-wide setting: the command line asks for it, a library
caller never gets it behind its back.
"""
from __future__ import annotations

_M_TRIM_THRESHOLD = -1      # glibc's mallopt parameters (malloc.h)
_M_MMAP_THRESHOLD = -3
_KEEP_BYTES = 1 << 30

BIG_INPUT_BYTES = 4 << 20   # a scene file at least this big is worth the setting


def keep_freed_memory() -> bool:
    """Ask glibc's malloc to keep blocks up to 1 GiB on its heap and not to give freed
    memory back; False where the C library has no mallopt (musl, macOS)."""
    import ctypes

    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (AttributeError, OSError):
        return False
    return bool(mallopt(_M_MMAP_THRESHOLD, _KEEP_BYTES)) and \
        bool(mallopt(_M_TRIM_THRESHOLD, _KEEP_BYTES))


def tune_for(path: str) -> None:
    """`keep_freed_memory` when the scene file at `path` is big (nothing for stdin or a
    file that is not there: loading it reports that)."""
    import os

    try:
        big = os.stat(path).st_size >= BIG_INPUT_BYTES
    except (OSError, ValueError):
        return
    if big:
        keep_freed_memory()
