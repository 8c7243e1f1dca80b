"""Connecting to a Dask distributed cluster (`--scheduler`), with clear errors.

Dask's wire protocol pickles: whoever answers at the scheduler's address can run code
in the client, and a plain `tcp://` scheduler accepts anyone who can reach it. Use
`tls://` with a `distributed.Security` configuration, or a scheduler bound to a private
interface (README, "On a cluster").
"""
from __future__ import annotations

from .diagnostics import GenCompileError


def require_dask():
    """The `distributed` module, or a GenCompileError naming the extra to install."""
    try:
        import distributed
    except ImportError:
        raise GenCompileError("--scheduler needs Dask's distributed package: install the "
                              "cluster extra, pip install 'gencompile[cluster]'") from None
    return distributed


def client(address: str):
    """A `distributed.Client` for `address`; a GenCompileError when Dask is missing or
    the scheduler cannot be reached."""
    Client = require_dask().Client
    try:
        return Client(address, timeout="30s")
    except (OSError, TimeoutError, ValueError) as e:
        raise GenCompileError(f"cannot connect to the Dask scheduler at {address}: {e}") from None
