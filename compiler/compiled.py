"""The literal path's compiled core: C extensions that `pip install` builds beside the
Python modules (gencompile._scan, gencompile.backends._sdl_rows).

Each does one job the numpy code also does, and gives the same result: the numpy code
stays the reference the tests compare it with, and the fallback where the core was not
built (no C compiler at install time) or GENCOMPILE_NO_CORE=1 is set.
"""
from __future__ import annotations

import importlib
import os

ENABLED = os.environ.get("GENCOMPILE_NO_CORE", "") in ("", "0")


def core(name: str):
    """The compiled module `name` (for example "gencompile._scan"), or None when it was not
    built or the core is turned off."""
    if not ENABLED:
        return None
    try:
        return importlib.import_module(name)
    except ImportError:
        return None
