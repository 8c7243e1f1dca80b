"""What is made of a file's content, kept for the next compile in the same process.

A preview or a batch compiles many times in one process; parsing a font, a mesh, a DXF
drawing or a height image once per content (its sha256) makes the next compile cheap.
Each cache keeps its `size` most recently used entries, so a long preview session that
saves a big mesh a hundred times holds a few versions of it, not all of them.
"""
from __future__ import annotations

from collections import OrderedDict


class ContentCache:
    """A least-recently-used map from a content key to what was made of it."""

    def __init__(self, size: int = 8):
        self.size = size
        self._entries: OrderedDict = OrderedDict()

    def get(self, key, make):
        """The entry of `key`, made by `make()` when it is not kept (an exception from
        `make` keeps nothing)."""
        if key in self._entries:
            self._entries.move_to_end(key)
            return self._entries[key]
        value = make()
        self._entries[key] = value
        if len(self._entries) > self.size:
            self._entries.popitem(last=False)
        return value

    def __len__(self) -> int:
        return len(self._entries)
