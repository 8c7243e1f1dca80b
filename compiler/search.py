"""OpenSCAD's search() and rands(), for expressions (gencompile.lists lists them)."""
from __future__ import annotations

import numpy as np

from .values import Value, kind_name, lst, num


def _canon(ev, v: Value, node):
    """An unbatched Value as a plain Python value, for equality as OpenSCAD has it (a
    vector equals the list of its three numbers)."""
    if v.batched:
        from .lists import per_member
        raise per_member(ev, "search() over values that differ per instance of a generator "
                         "is not supported here", node)
    if v.kind == "number":
        return float(v.a)
    if v.kind == "string":
        return ("s", str(v.a[()]))
    if v.kind in ("vector3", "vector2"):
        return tuple(float(c) for c in v.a)
    if v.kind == "list":
        return tuple(_canon(ev, i, node) for i in v.a)
    raise ev.err(f"search() cannot compare {kind_name(v)}", node)


def _whole(ev, v: Value, node, what):
    if v.kind != "number" or v.batched or v.a != np.round(v.a) or v.a < 0:
        raise ev.err(f"search()'s {what} is a whole number from 0", node)
    return int(v.a)


def search(ev, n, args):
    """search(match, table, num_returns_per_match = 1, index_col_num = 0), as OpenSCAD
    2021: a number gives the indices of the rows equal to it (or whose column
    index_col_num is); a string searches each of its characters (in a string table, or in
    column index_col_num of the rows), a list each of its items. With num_returns 1, a
    found item gives its first index; otherwise a list of up to num_returns indices
    (0: all). A character not found is left out when num_returns is 1, as OpenSCAD does
    (it warns); an item of a list not found gives []."""
    match, table = args[0], args[1]
    count = _whole(ev, args[2], n.args[2], "num_returns_per_match") if len(args) > 2 else 1
    col = _whole(ev, args[3], n.args[3], "index_col_num") if len(args) > 3 else 0
    if table.kind == "string":
        rows = [("s", c) for c in _canon(ev, table, n.args[1])[1]]
        plain = True
    elif table.kind in ("list", "vector3"):
        rows = list(_canon(ev, table, n.args[1]))
        plain = False
    else:
        raise ev.err(f"search() looks in a string or a list, not {kind_name(table)}",
                     n.args[1])

    def found(key, by_char):
        hits = []
        for j, row in enumerate(rows):
            if by_char and not plain:       # a character against column `col` of a row
                hit = isinstance(row, tuple) and row[:1] != ("s",) and col < len(row) \
                    and row[col] == key
            else:
                hit = (col == 0 and row == key) or (
                    isinstance(row, tuple) and row[:1] != ("s",) and col < len(row)
                    and row[col] == key)
            if hit:
                hits.append(num(float(j)))
                if count and len(hits) >= count:
                    break
        return hits

    key = _canon(ev, match, n.args[0])
    if match.kind == "number":
        return lst(found(key, False))
    if match.kind == "string":
        out = []
        for c in key[1]:
            hits = found(("s", c), True)
            if count == 1:
                out.extend(hits)
            else:
                out.append(lst(hits))
        return lst(out)
    out = []
    for item in key:
        hits = found(item, False)
        out.append(hits[0] if count == 1 and hits else lst(hits))
    return lst(out)


def rands(ev, n, args):
    """rands(min, max, count, seed = 0): `count` numbers, item i being
    min + (max - min) * rand(i, seed): the same on every run, but not the numbers
    OpenSCAD's own generator draws (a translation pins values where they matter)."""
    from .functions import _hash01
    for a, node in zip(args, n.args):
        if a.batched:
            raise ev.err("rands()'s arguments cannot differ per instance of a generator", node)
    lo, hi = float(args[0].a), float(args[1].a)
    k = float(args[2].a)
    if k != int(k) or k < 0:
        raise ev.err("rands()'s count is a whole number from 0", n.args[2])
    if k > ev.max_list:
        raise ev.err(f"rands() of {int(k)} numbers is more than the limit of {ev.max_list} "
                     "(raise it with --max-list-length)", n.args[2])
    from .lists import spend
    spend(ev, int(k), n)
    seed = float(args[3].a) if len(args) > 3 else 0.0
    r = lo + (hi - lo) * _hash01(np.arange(int(k), dtype=float), seed)
    return lst(num(x) for x in r)
