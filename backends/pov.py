"""POV-Ray 3.7 SDL: one handler per IR node type, found by the node's class name.

Instance sets are written with one format string per template and numpy columns for
the per-instance values, so a million spheres cost one `%` formatting pass rather than
a million Python calls.
"""
from __future__ import annotations

import re

import numpy as np

from gencompile import ir, kinds, library
from gencompile import materials as lib
from gencompile.backends.pov_patterns import PovPatterns
from gencompile.compiled import core
from gencompile.diagnostics import format_path
from gencompile.backends.pov_sweeps import NATIVE_IF, SweepsSDL
from gencompile.text import sdl_comment, source_name

from .pov_looks import PovLooks
from .pov_implicit import ImplicitSDL
from .pov_data import DataShapes
from .pov_meshes import MeshesSDL
from .pov_fractals import FractalsSDL

_IDENTIFIER = r"[A-Za-z_][A-Za-z0-9_]*"     # a regex, compiled at its first use

NAME = "pov"
EXTENSIONS = (".pov",)
DESCRIPTION = "POV-Ray 3.7 scene description language"

_HOLE = "\x01"          # a per-instance value inside a template, replaced by %.8g
_CHUNK = 65536          # instances formatted per pass
_LINE = 90              # an object whose text is at most this wide is written on one line

def _clean(a):
    a = np.asarray(a, dtype=float)
    return np.where(np.abs(a) < 1e-12, 0.0, a) + 0.0


def num(x) -> str:
    """A number as SDL: up to 8 significant digits, no '-0'."""
    if type(x) is not float and not isinstance(x, np.generic) \
            and not (isinstance(x, np.ndarray) and x.ndim == 0):
        return "%.8g" % float(_clean(x))
    f = float(x)   # one number: _clean's arithmetic without building arrays
    if abs(f) < 1e-12:
        f = 0.0
    return "%.8g" % (f + 0.0)


def emit(scene: ir.Scene, options: dict | None = None, result=None) -> str:
    """The scene as POV-Ray SDL text."""
    return PovGenerator(scene, options or {}).generate()


class PovGenerator(PovLooks, SweepsSDL, ImplicitSDL, PovPatterns, DataShapes, MeshesSDL,
                   FractalsSDL):
    HOLE = _HOLE
    num = staticmethod(num)

    def __init__(self, scene: ir.Scene, options: dict):
        self.scene = scene
        self.options = options
        self.includes: set = set()
        self.lines: list = []
        self.cols: list | None = None      # per-instance columns while writing a template
        self.size = 0                      # bytes of instance text written so far
        self.utf8 = False                  # a string needs `charset utf8`
        self.layout = None     # a literal run's template: its one-line and block forms

    # ------------------------------------------------------------ values

    def scalar(self, a) -> str:
        a = np.asarray(a)
        if self.cols is not None and a.ndim == 1:
            self.cols.append(a)
            return _HOLE
        return num(a)

    def vec(self, a) -> str:
        a = np.asarray(a)
        if self.cols is not None and a.ndim == 2:
            for i in range(3):
                self.cols.append(a[:, i])
            return f"<{_HOLE}, {_HOLE}, {_HOLE}>"
        return f"<{num(a[0])}, {num(a[1])}, {num(a[2])}>"

    def color(self, c: ir.Color) -> str:
        if c.name is not None and c.filter == 0 and c.transmit == 0:
            self.includes.add(lib.COLORS_INCLUDE)
            return f"color {c.name}"
        if c.filter or c.transmit:
            rgb = np.broadcast_to(c.rgb, (3,)) if np.ndim(c.rgb) == 1 else c.rgb
            body = self.vec(rgb)[1:-1]
            return f"rgbft <{body}, {num(c.filter)}, {num(c.transmit)}>"
        return f"rgb {self.vec(c.rgb)}"

    # ------------------------------------------------------------ document

    def generate(self) -> str:
        s = self.scene
        body: list = []
        self.lines = body
        self.settings(s.settings)
        self.environment(s)
        self.camera(s.camera)
        for light in s.lights:
            self.light(light)
        parts = ([self.pigment(s.default_pigment)] if s.default_pigment is not None else []) \
            + ([self.finish(s.default_finish, default=True)] if s.default_finish is not None else []) \
            + ([self.normal(s.default_normal)] if s.default_normal is not None else [])
        if parts:
            self.line("")
            self.line(f"#default {{ {' '.join(parts)} }}")
        for d in s.definitions:
            if d.dimension == 2:      # a 2D region: only sweeps' profiles use it
                continue
            self.line("")
            self.line(f"// define.{sdl_comment(d.name)} (line {d.span.line})")
            head = f"#declare {self.def_name(d)} ="
            self.node(d.body, 0, head=head)
        for node in s.objects:
            if isinstance(node, ir.InstanceSet) and node.literal is not None:
                self.literal_run(node)
                continue
            self.line("")
            self.line(f"// {sdl_comment(format_path(node.span.path))} (line {node.span.line})")
            self.node(node, 0, parent="top")
        header = [f"// Generated by gencompile from {source_name(s.source_file)}; "
                  "edit the YAML, not this file.",
                  f"#version {num(s.version) if s.version is not None else '3.7'};", ""]
        if self.utf8:          # a text beyond ASCII (its \uXXXX escapes read as Unicode)
            header[-1:-1] = ["global_settings { charset utf8 }"]
        for inc in sorted(self.includes):
            header.append(f'#include "{inc}"')
        if self.includes:
            header.append("")
        return "\n".join(header + body + [""])     # its last line ended: no copy to add it

    def line(self, text: str, depth: int = 0):
        self.lines.append("  " * depth + text if text else "")

    def def_name(self, d: ir.Definition) -> str:
        if not re.fullmatch(_IDENTIFIER, str(d.name)):   # the loader's grammar guarantees it
            from gencompile.diagnostics import BackendError
            raise BackendError(f"definition name '{d.name}' is not an SDL identifier", d.span)
        return f"Def_{d.name}"

    # ------------------------------------------------------------ materials

    def material(self, m: ir.Material) -> str:
        if m.layers:
            text = self.layered(m)
        elif m.texture_map:
            text = f"texture {{ {self.texture_body(m)} }}"
        else:
            text = self.plain_material(m)
        if m.library is not None and m.library not in lib.TEXTURES:   # written by value
            text = f"/* {m.library}, {library.include_of(m.library)} */ {text}"
        return text

    def plain_material(self, m: ir.Material) -> str:
        if m.library is not None and m.library in lib.TEXTURES:
            self.includes.add(lib.TEXTURES[m.library]["include"])
            extra = []
            if "pigment" in m.overrides:
                extra.append(self.pigment(m.pigment))
            if "finish" in m.overrides:
                extra.append(self.finish(m.finish))
            if "normal" in m.overrides:
                extra.append(self.normal(m.normal))
            tex = f"texture {{ {' '.join([m.library] + extra)} }}"
            return tex if m.interior is None else f"{tex} {self.interior(m.interior)}"
        parts = []
        if m.pigment is not None:
            parts.append(self.pigment(m.pigment))
        if m.finish is not None:
            parts.append(self.finish(m.finish))
        elif m.library is not None and self.scene.default_finish is not None:
            # a library texture has the finish it had when its file was included, before
            # the scene's #default: POV-Ray's own default
            parts.append(self.finish(ir.Finish()))
        if m.normal is not None:
            parts.append(self.normal(m.normal))
        elif m.library is not None and self.scene.default_normal is not None:
            parts.append("normal { bumps 0 }")   # a library texture has no #default normal
        if m.interior is not None:
            parts.append(self.interior(m.interior))
        parts.extend(m.sdl_extra)
        return " ".join(parts)


    def transform(self, t: ir.Transform) -> str:
        if t.op == "matrix":
            v = np.asarray(t.value)
            if self.cols is not None and v.ndim == 3:
                flat = v.reshape(len(v), 12)
                for i in range(12):
                    self.cols.append(flat[:, i])
                return "matrix <" + ", ".join([_HOLE] * 12) + ">"
            return "matrix <" + ", ".join(num(x) for x in v.reshape(12)) + ">"
        return f"{t.op} {self.vec(t.value)}"

    # ------------------------------------------------------------ objects

    def node(self, n: ir.Node, depth: int, parent: str = "union", head: str | None = None):
        handler = getattr(self, "node_" + type(n).__name__.lower())
        handler(n, depth, parent, head)

    def modifiers(self, n: ir.Node, depth: int, skip_material: bool = False):
        if n.material is not None and not skip_material:
            self.line(self.material(n.material), depth)
        if n.clipped_by or n.bounded_by:     # in the object's own frame: before transforms
            self.clip_modifiers(n, depth)
        for t in n.transforms:
            self.line(self.transform(t), depth)
        flags = [f for f in ("hollow", "no_shadow") if getattr(n, f)]
        if flags:
            self.line(" ".join(flags), depth)
        if n.photons is not None:
            self.line(self.object_photons(n.photons), depth)

    def _open(self, keyword: str, head: str | None, depth: int):
        self.line(f"{head} {keyword} {{" if head else f"{keyword} {{", depth)

    def _simple(self, keyword: str, args: str, n: ir.Node, depth: int, head, extra=()):
        inner = []
        saved, self.lines = self.lines, inner
        for e in extra:
            self.line(e)
        self.modifiers(n, 0)
        self.lines = saved
        prefix = f"{head} " if head else ""
        width = len(prefix) + len(keyword) + len(args) + sum(len(ln) + 1 for ln in inner)
        block = [(f"{prefix}{keyword} {{", depth), (args, depth + 1),
                 *((ln, depth + 1) for ln in inner), ("}", depth)]
        if self.layout is not None:      # both forms: instances() picks one per member
            holes = args.count(_HOLE) + sum(ln.count(_HOLE) for ln in inner)
            self.layout.append((width - holes * len(_HOLE), holes,
                                ["  " * d + t for t, d in block]))
            width = 0
        if width <= _LINE:
            tail = "".join(" " + ln for ln in inner)
            self.line(f"{prefix}{keyword} {{ {args}{tail} }}", depth)
        else:
            for text, d in block:
                self.line(text, d)

    def node_sphere(self, n: ir.Sphere, depth, parent, head):
        self._simple("sphere", f"{self.vec(n.center)}, {self.scalar(n.radius)}", n, depth, head)

    def node_box(self, n: ir.Box, depth, parent, head):
        self._simple("box", f"{self.vec(n.corner1)}, {self.vec(n.corner2)}", n, depth, head)

    def node_cylinder(self, n: ir.Cylinder, depth, parent, head):
        args = f"{self.vec(n.base)}, {self.vec(n.cap)}, {self.scalar(n.radius)}"
        self._simple("cylinder", args, n, depth, head, ["open"] if n.open else [])

    def node_cone(self, n: ir.Cone, depth, parent, head):
        args = (f"{self.vec(n.base)}, {self.scalar(n.base_radius)}, "
                f"{self.vec(n.cap)}, {self.scalar(n.cap_radius)}")
        self._simple("cone", args, n, depth, head, ["open"] if n.open else [])

    def node_torus(self, n: ir.Torus, depth, parent, head):
        self._simple("torus", f"{self.scalar(n.major)}, {self.scalar(n.minor)}", n, depth, head)

    def node_plane(self, n: ir.Plane, depth, parent, head):
        self._simple("plane", f"{self.vec(n.normal)}, {self.scalar(n.distance)}", n, depth, head)

    def node_quadric(self, n, depth, parent, head):
        args = (f"{self.vec(n.squares)}, {self.vec(n.products)}, {self.vec(n.linear)}, "
                f"{self.scalar(n.constant)}")
        self._simple("quadric", args, n, depth, head)

    def node_disc(self, n: ir.Disc, depth, parent, head):
        args = f"{self.vec(n.center)}, {self.vec(n.normal)}, {self.scalar(n.radius)}"
        if np.any(np.asarray(n.hole_radius) != 0):
            args += f", {self.scalar(n.hole_radius)}"
        self._simple("disc", args, n, depth, head)

    def node_trianglemesh(self, n: ir.TriangleMesh, depth, parent, head):
        """A kind POV-Ray has no object for, as the mesh2 a lowering pass made of it."""
        self._open("mesh2", head, depth)
        self.line(f"// {n.source}, as a mesh", depth + 1)
        v = _clean(n.vertices)
        self.line(f"vertex_vectors {{ {len(v)},", depth + 1)
        self.lines.append(_rows("  " * (depth + 2) + "<%.8g, %.8g, %.8g>,\n", v)[:-2])
        self.line("}", depth + 1)
        self.line(f"face_indices {{ {len(n.triangles)},", depth + 1)
        self.lines.append(_rows("  " * (depth + 2) + "<%d, %d, %d>,\n", n.triangles)[:-2])
        self.line("}", depth + 1)
        self.line("inside_vector <0, 0, 1>", depth + 1)   # closed: it has an inside for CSG
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def node_use(self, n: ir.Use, depth, parent, head):
        self._simple("object", self.def_name(n.definition), n, depth, head)

    def node_csg(self, n: ir.CSG, depth, parent, head):
        self._open(n.op, head, depth)
        for i, c in enumerate(n.children):
            ctx = n.op if not (n.op == "difference" and i > 0) else "union"
            self.node(c, depth + 1, parent=ctx)
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def literal_run(self, n: ir.InstanceSet):
        """Top-level objects written out one by one in the scene, each with its comment,
        as `generate` writes any top-level object."""
        run = n.literal
        where = sdl_comment(format_path(run.path)).replace("%", "%%")
        lead = "\n// " + where + "[%d] (line %d)\n"
        index = np.arange(run.first, run.first + n.count, dtype=float)
        self.literal_instances(n.template, n.count, 0, lead, [index, run.lines.astype(float)])

    def literal_instances(self, t, count, depth, lead="", lead_cols=()):
        """Siblings written out one by one: each member on one line or as a block, by its
        own width, exactly as the member alone would be written."""
        self.layout = []
        try:
            self.instances(t, count, depth, lead, lead_cols)
        finally:
            self.layout = None

    def node_instanceset(self, n: ir.InstanceSet, depth, parent, head):
        if n.literal is not None:     # siblings written out one by one, as they were
            self.literal_instances(n.template, n.count, depth)
            return
        t = n.template
        shared = t.material is not None and not _material_batched(t.material)
        wrap = parent in ("top", "union") or head is not None or n.material is not None \
            or n.transforms or n.hollow or n.no_shadow or n.clipped_by or n.bounded_by
        if wrap:
            self._open("union", head, depth)
            self.line(f"// {n.count} instances", depth + 1)
            inner = depth + 1
        else:
            inner = depth
        hoist = wrap and shared
        saved_mat = t.material
        if hoist:
            t.material = None
        self.instances(t, n.count, inner)
        t.material = saved_mat
        if wrap:
            if hoist:
                self.line(self.material(saved_mat), depth + 1)
            self.modifiers(n, depth + 1)
            self.line("}", depth)

    def instances(self, t: ir.Node, count: int, depth: int, lead: str = "", lead_cols=()):
        """Write `count` copies of template `t`, filling per-instance values from columns;
        each copy after `lead` (a format with holes for `lead_cols`)."""
        saved_lines, saved_cols = self.lines, self.cols
        self.lines, self.cols = [], []
        self.node(t, depth, parent="union")
        layout, self.layout = self.layout, None
        text = "\n".join(self.lines) + "\n"
        cols = self.cols
        self.lines, self.cols = saved_lines, saved_cols
        if not cols and not lead:
            self.lines.extend(text[:-1].split("\n") * count)
            return
        cols = list(lead_cols) + cols
        columns = [np.broadcast_to(np.asarray(c, dtype=float), (count,)) for c in cols]
        specs, lead_s = _lead_specs(lead)
        if layout:                # each member on one line or as a block, by its width
            (fixed, holes, block), = layout
            block = lead_s + ("\n".join(block) + "\n").replace("%", "%%").replace(_HOLE, "%s")
            measured = len(cols) - holes          # the columns before the holes
        else:                     # one form for all: no width to work out
            fixed, holes, block = 0, len(cols) - len(specs), None
            measured = len(cols)
        cell_specs = specs + ["%s"] * (len(cols) - holes - len(specs)) + ["%.8g"] * holes
        one = lead_s + text.replace("%", "%%").replace(_HOLE, "%s")
        forms = (one, one if block is None else block)
        forms += tuple(re.sub(_SPEC, lambda m, it=iter(cell_specs): m.group()
                              if m.group() == "%%" else next(it), f) for f in forms)
        limit = self.options.get("max_output_bytes")
        for start in range(0, count, _CHUNK):    # each chunk a "line": the join ends it
            chunk = _laid_out(columns, start, min(start + _CHUNK, count), cell_specs, measured,
                              fixed, forms, trim=True)
            self.lines.append(chunk)
            self.size += len(chunk) + 1
            if limit is not None and self.size > limit:   # stop before the memory is spent
                from gencompile.diagnostics import LimitError
                raise LimitError(f"the SDL grows past the output limit of {limit} bytes here "
                                 "(raise it with --max-output-bytes)", t.span)


def _chunk(columns: list, start: int, stop: int) -> np.ndarray:
    """Rows start..stop of the columns as one table, cleaned as _clean cleans (built a
    chunk at a time: no table of every instance in memory)."""
    part = np.empty((stop - start, len(columns)))
    for j, c in enumerate(columns):
        part[:, j] = c[start:stop]
    part[np.abs(part) < 1e-12] = 0.0
    part += 0.0                               # -0.0 becomes 0.0
    return part


_ROWS = core("gencompile.backends._sdl_rows")     # _laid_out in C, or None
_CORE_SPECS = {"%.8g": "g", "%d": "d", "%s": "r"}  # the specs it writes as Python's % does


def _laid_out(columns: list, start: int, stop: int, specs: list, lead: int, fixed: int,
              forms: tuple, trim: bool = False) -> str:
    """Rows start..stop of the columns written each in its own form: one line when its
    text (`fixed` and its cells after the first `lead`) is at most _LINE wide, else a
    block (with `trim`, the text without its last newline). `forms`: the two with a %s per
    column, then the two with each column's own spec (`specs`: the lead's, then %.8g);
    two equal forms write every row alike. In one C pass, straight from the columns, when
    the compiled core is there and knows every spec; else by numpy and Python's `%`."""
    if _ROWS is not None and all(s in _CORE_SPECS for s in specs):
        one, block = _pieces(forms[0]), _pieces(forms[1])
        if one is not None and block is not None and len(one) == len(block) == len(specs) + 1:
            text = _ROWS.laid_out(tuple(np.asarray(c, dtype=np.float64) for c in columns),
                                  start, stop,
                                  "".join(_CORE_SPECS[s] for s in specs).encode("ascii"),
                                  lead, fixed, _LINE, one, block, trim)
            if text is not None:
                return text
    text = _laid_out_numpy(_chunk(columns, start, stop), specs, lead, fixed, forms)
    return text[:-1] if trim else text


def _pieces(form: str):
    """The literal pieces of `form` around its %s holes ("%%" unescaped), or None when it
    has another spec or a lone %."""
    pieces, piece, start, taken = [], [], 0, 0
    for m in re.finditer(_SPEC, form):
        taken += m.group().count("%")
        piece.append(form[start:m.start()])
        start = m.end()
        if m.group() == "%%":
            piece.append("%")
        elif m.group() == "%s":
            pieces.append("".join(piece))
            piece = []
        else:
            return None
    piece.append(form[start:])
    pieces.append("".join(piece))
    if form.count("%") != taken:
        return None                                   # a % no spec took
    return tuple(pieces)


def _laid_out_numpy(part: np.ndarray, specs: list, lead: int, fixed: int, forms: tuple) -> str:
    """_laid_out by numpy and Python's `%` (the reference of the C pass). The widths of the %.8g
    columns (after the first `lead`) are bounded (_g8_bounds) or worked out (_g8_lengths)
    from the numbers when that is sure, and the rows written straight from them;
    otherwise every cell is formatted once by its spec, in one pass, and those strings
    give the widths and fill the forms."""
    rows, width = part.shape
    if forms[0] == forms[1]:  # one form for every row: no widths
        return (forms[2] * rows) % tuple(part.ravel().tolist())
    if width > lead:          # each row's width worked out without writing its numbers
        with np.errstate(all="ignore"):
            values = part[:, lead:].ravel()
            widest = fixed + _g8_bounds(values).reshape(rows, width - lead).sum(axis=1)
            if widest.max() <= _LINE:             # every row on one line
                lengths, sure = np.zeros(len(values), np.int64), True
            else:
                lengths, sure = _g8_lengths(values)
        if np.all(sure):
            widths = fixed + lengths.reshape(rows, width - lead).sum(axis=1)
            values = part.ravel().tolist()
            return "".join((forms[2 + form] * (stop - start)) % tuple(values[start * width:
                                                                              stop * width])
                           for start, stop, form in _segments((widths > _LINE).astype(np.int8),
                                                              rows))
    joined = ("\n".join(specs) + "\n") * rows % tuple(part.ravel().tolist())
    strings = joined.split("\n")
    del strings[-1]
    if width > lead:
        ends = np.flatnonzero(np.frombuffer(joined.encode("ascii"), np.uint8) == 10)
        lengths = np.diff(ends, prepend=-1) - 1
        widths = fixed + lengths.reshape(rows, width)[:, lead:].sum(axis=1)
    else:
        widths = np.full(rows, fixed)
    del joined
    formats = (widths > _LINE).astype(np.int8)
    out = []
    for start, stop, form in _segments(formats, rows):
        out.append((forms[form] * (stop - start)) % tuple(strings[start * width:stop * width]))
    return "".join(out)


def _g8_lengths(v: np.ndarray):
    """(len("%.8g" % x) for each x of `v`, where that is sure): False where the rounding
    to 8 digits is too close to call in floating point, or x is not finite or is
    beyond 1e-15..1e29 (those rows are written and measured instead)."""
    a = np.abs(v)
    finite = np.isfinite(a)
    safe = np.where((a == 0) | ~finite, 1.0, a)
    x = np.floor(np.log10(safe)).astype(np.int64)      # the decimal exponent
    for _ in range(2):                     # log10 may be one off near a power of ten
        y = _scaled(safe, x)
        x += (y >= 1e8).astype(np.int64) - (y < 1e7).astype(np.int64)
    y = _scaled(safe, x)                   # the 8 digits, one correctly rounded operation
    sure = finite & (np.abs(7 - x) <= 22) & (y >= 1e7) & (y < 1e8)
    sure &= np.abs(y - np.floor(y) - 0.5) > 1e-6
    m = np.rint(y).astype(np.int64)
    up = m >= 100_000_000                  # 99999999.7 rounds to 1e8: one digit more
    x += up
    m = np.where(up, 10_000_000, m)
    zeros = np.zeros(len(m), np.int64)     # trailing zeros of the 8 digits, which %g drops
    for k in range(1, 8):
        zeros += m % _TENS_INT[k] == 0
    digits = 8 - zeros
    exp_form = (x < -4) | (x >= 8)
    exp_len = np.where(digits > 1, digits + 1, 1) + 2 + np.where(np.abs(x) >= 100, 3, 2)
    decimals = np.maximum(digits - x - 1, 0)
    fixed_len = np.where(x >= 0, x + 1 + np.where(decimals > 0, decimals + 1, 0), 1 - x + digits)
    out = np.where(exp_form, exp_len, fixed_len) + np.signbit(v)
    zero = a == 0
    return np.where(zero, 1 + np.signbit(v), out), sure | zero


def _g8_bounds(v: np.ndarray) -> np.ndarray:
    """An upper bound of len("%.8g" % x) for each x of `v`, cheaper than the length: a
    whole number below 1e7 has its digits and sign; another number at most 8 digits,
    a dot, a sign and, below 1, the zeros after the dot; 16 covers every exponent form.
    A number below 1e4 that is the double nearest some k/1000 (most exported numbers) is
    written as that decimal, whose at most 7 digits the 8 keep: its digits before the dot,
    the dot, three after it and a sign."""
    a = np.abs(v)
    x = np.floor(np.log10(np.where(a == 0, 1.0, a)))    # may be one off: the bounds allow it
    whole = (v == np.rint(v)) & (a < 1e7)
    short = (a < 1e4) & (np.rint(v * 1000) / 1000 == v)
    out = np.where(whole, x + 3, np.where(short, np.maximum(x, 0) + 7, np.where(
        (x >= -3) & (x < 7), np.where(x >= 0, 11, 12 - x), 16)))
    return np.where(np.isfinite(v), out, 16).astype(np.int64)


def _scaled(a: np.ndarray, x: np.ndarray) -> np.ndarray:
    """a * 10**(7 - x), by one multiplication or division by an exact power of ten."""
    p = 7 - x
    q = np.minimum(np.abs(p), 22)
    return np.where(p >= 0, a * _TENS[q], a / _TENS[q])


_TENS = 10.0 ** np.arange(23)
_TENS_INT = 10 ** np.arange(8, dtype=np.int64)


def _lead_specs(lead: str) -> tuple:
    """(the conversion specs of format `lead`, `lead` with each of them made %s)."""
    specs = [m.group() for m in re.finditer(_SPEC, lead) if m.group() != "%%"]
    return specs, re.sub(_SPEC, lambda m: m.group() if m.group() == "%%" else "%s", lead)


_SPEC = r"%%|%[-#0 +]*[0-9]*(?:\.[0-9]+)?[diouxXeEfFgGcrsa]"    # a regex, compiled at its first use


def _segments(kinds: np.ndarray, longest: int):
    """(start, stop, kind) of the runs of equal values in `kinds`, each at most `longest`."""
    edges = np.flatnonzero(np.diff(kinds)) + 1
    bounds = np.concatenate(([0], edges, [len(kinds)]))
    for a, b in zip(bounds[:-1].tolist(), bounds[1:].tolist()):
        for s in range(a, b, longest):
            yield s, min(s + longest, b), int(kinds[a])


def _rows(fmt: str, table) -> str:
    table = np.asarray(table)
    return (fmt * len(table)) % tuple(table.ravel().tolist())


# What this backend writes natively (gencompile.lowering makes the rest mesh2): every
# kind with a node_<kind> handler, every camera and environment.
SUPPORTS = {"literal_runs": True, "defaults": True, "kinds": tuple(k.name for k in kinds.KINDS.values()
                           if hasattr(PovGenerator, "node_" + k.class_name.lower())),
            "native_if": NATIVE_IF}


def _material_batched(m: ir.Material) -> bool:
    if m.finish is not None and any(np.ndim(getattr(m.finish, k)) for k in ir.Finish.FIELDS):
        return True
    p = m.pigment
    if p is not None:
        if p.color is not None and np.ndim(p.color.rgb) > 1:
            return True
        if any(np.ndim(c.rgb) > 1 for _, c in p.color_map):
            return True
    return False
