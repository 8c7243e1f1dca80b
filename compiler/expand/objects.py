"""Objects: kinds from the registry, CSG, `if`, and the modifiers every object takes.

One path for a scalar object and a batch: `parts()` returns Parts (see .generators),
a scalar object being a batch of one.
"""
from __future__ import annotations

import os
import re

import numpy as np

from .. import ir, kinds
from ..diagnostics import ExpandError, LimitError, did_you_mean
from .generators import MAX_CSG_NESTING, Part, gather, gather_env, gather_material, reindexed
from ..tessellation import KEYS as TESSELLATION, merged, problem as tessellation_problem
from .values import Column, NeedsLoop, Scope

CONTROL = ("if", "then", "else")
MODIFIERS = ("translate", "rotate", "scale", "matrix", "transform", "material", "hollow",
             "no_shadow", "name", "repeat", "photons", "let", "clipped_by", "bounded_by",
             "segments", "fa", "fs")
CLIPS = ("clipped_by", "bounded_by")


def _is_object_param(k, env) -> bool:
    o = env.names.local.get(k) if isinstance(env.names, Scope) else env.names.get(k)
    return o is not None and o.kind == "object"


def kind_names() -> tuple:
    """Every kind key an object may have: the registry's kinds, then `if`."""
    return tuple(kinds.KINDS) + ("if",)


class Objects:
    """Object expansion (mixed into the Expander)."""

    def _kind(self, d, path, env=None) -> str:
        known = kind_names()
        found = [k for k in d if k in known or k in self.defs_src
                 or (env is not None and _is_object_param(k, env))]
        if len(found) == 1:
            kind = found[0]
            allowed = set(MODIFIERS) | ({"then", "else"} if kind == "if" else set())
            for k in d:
                if k != kind and k not in allowed:
                    raise ExpandError(f"unknown key '{k}' in {kind}"
                                      f"{did_you_mean(k, allowed)}", self.span(path + (k,), key=True))
            return kind
        if len(found) > 1:
            raise ExpandError(f"an object has one kind, but this one has {len(found)}: "
                              f"{', '.join(found)} (put them in a union)",
                              self.span(path + (found[1],), key=True))
        others = [k for k in d if k not in MODIFIERS]
        if others:
            k = others[0]
            held = env.names.local.get(k) if env is not None and isinstance(env.names, Scope) \
                else None
            if held is not None:
                from ..values import kind_name
                raise ExpandError(f"'{k}' holds {kind_name(held)}, not an object (an object "
                                  "argument is a mapping with its kind, such as {sphere: ...})",
                                  self.span(path + (k,), key=True))
            cands = list(known) + list(self.defs_src) + list(MODIFIERS)
            raise ExpandError(f"unknown object kind or definition '{k}'{did_you_mean(k, cands)}",
                              self.span(path + (k,), key=True))
        raise ExpandError("this object has no kind: add one of " + ", ".join(known)
                          + " or the name of a definition", self.span(path))

    def node(self, d, path, env) -> list:
        """Expand one object mapping at scalar level into IR nodes (spliced into the parent)."""
        return [p.node for p in self.parts(d, path, env)]

    def parts(self, d, path, env) -> list:
        """Expand one object mapping into Parts of env's batch (see .generators)."""
        kind = self._kind(d, path, env)
        if "repeat" in d:
            return self.generator(d, path, env)
        if env.n is not None and isinstance(d.get("name"), dict):
            raise NeedsLoop          # a name per instance: member by member
        if "let" in d:
            d, env = self.with_let(d, path, env)
        if kind == "if":
            return self._if(d, path, env)
        if _is_object_param(kind, env):     # a template's object argument, by its name
            return self.object_param(kind, d, path, env)
        if kind in self.defs_src and kind not in kinds.KINDS:
            return self.call(kind, d, path, env)
        k = kinds.get(kind)
        if not k.family:
            self.check_dimension(k.name, k.dimension, path + (kind,))
        if not k.list_form:
            node = self._primitive(k, d[kind], path + (kind,), env)
            return self.modify([Part(node, env.n, None)], d, path, env)
        self._enter_csg(path)
        try:
            parts = self.children(d[kind], kind, path + (kind,), env)
        finally:
            self.csg_depth -= 1
        if all(p.origin is None for p in parts):
            op = {"op": kind} if k.family else {}
            node = k.node(span=self.span(path), children=[p.node for p in parts], **op)
            return self.modify([Part(node, env.n, None)], d, path, env)
        if kind != "union":   # only a union's members may be instance sets of other sizes
            raise NeedsLoop
        return self.modify(parts, d, path, env)

    def children(self, items, op, path, env) -> list:
        """A CSG node's members; in a union, sibling calls of one template expand together."""
        groups = self.call_groups(items) if op == "union" else {}
        if op == "union" and not groups:
            return self.items_parts(items, path, env,
                                    lambda i: self.parts(items[i], path + (i,), env))
        parts = []
        grouped = {j for g in groups.values() for j in g}
        for i, c in enumerate(items):
            if i in groups:
                g = groups[i]
                parts.extend(self.batch(
                    env, lambda g=g: self.grouped_call(items, g, path, env),
                    lambda g=g: [n for j in g for n in self.node(items[j], path + (j,), env)]))
            elif i not in grouped:
                parts.extend(self.parts(c, path + (i,), env))
        return parts

    def modify(self, parts, d, path, env) -> list:
        """Apply the modifiers of mapping `d` to each part, per instance of the batch."""
        own = self.transforms(d, path, env)
        mat = self.material(d["material"], path + ("material",), env) if "material" in d else None
        clips = {k: self._clip_objects(d[k], path + (k,), env) for k in CLIPS if k in d}
        tess = self._tessellation(d, path, env)
        for p in parts:
            if clips:
                p.node = self._clipped(p.node, clips, path)
            node = p.node
            if own:
                node.transforms = node.transforms + [
                    ir.Transform(t.op, gather(t.value, p.origin, 2 if t.op == "matrix" else 1),
                                 t.path)
                    for t in own]
            if mat is not None and node.material is None:   # an object's own material wins
                node.material = gather_material(mat, p.origin)
            node.hollow = node.hollow or bool(d.get("hollow"))
            node.no_shadow = node.no_shadow or bool(d.get("no_shadow"))
            if "photons" in d and node.photons is None:
                node.photons = self._object_photons(d["photons"], path + ("photons",), env)
            if tess is not None:     # the object's own values win over those around it
                node.tessellation = merged(node.tessellation, tess)
        if "name" in d and len(parts) == 1 and parts[0].origin is None:
            parts[0].node.name = self._name(d["name"], path + ("name",), env)
        return parts

    def _tessellation(self, d, path, env):
        """(segments, fa, fs) of mapping `d`'s own options, or None (gencompile.tessellation)."""
        if not any(k in d for k in TESSELLATION):
            return None
        out = []
        for k in TESSELLATION:
            if k not in d:
                out.append(None)
                continue
            v = self.scalar(d[k], path + (k,), env)
            wrong = tessellation_problem(k, v)
            if wrong:
                raise ExpandError(wrong, self.span(path + (k,)))
            out.append(int(v) if k == "segments" else v)
        self.tessellated = True
        return tuple(out)

    def _name(self, v, path, env) -> str:
        """An object's name: a literal, or {expr: ...} giving a string (checked as the
        schema checks a literal one)."""
        if not isinstance(v, dict):
            return v
        from ..schema_build import NAME_FORBIDDEN, NAME_MAX
        name = self.string(v["expr"], path + ("expr",), env)
        if re.search(f"[{NAME_FORBIDDEN}]", name):
            raise ExpandError("a name is one line of text without control characters",
                              self.span(path + ("expr",)))
        if len(name) > NAME_MAX:
            raise ExpandError(f"a name has at most {NAME_MAX} characters",
                              self.span(path + ("expr",)))
        return name

    def _clip_objects(self, v, path, env) -> list:
        """The objects of a clipped_by / bounded_by (one object or a list), in the
        object's own frame; inside a vectorised generator, member by member."""
        if env.n is not None:
            raise NeedsLoop
        items = v if isinstance(v, list) else [v]
        sub = (lambda i: path + (i,)) if isinstance(v, list) else (lambda i: path)
        return [n for i, c in enumerate(items) for n in self.node(c, sub(i), env)]

    def _clipped(self, node, clips: dict, path):
        """`node` with the clips, in its current frame: a node already transformed or
        clipped is first wrapped in a union of one, which takes them."""
        if node.transforms or node.clipped_by or node.bounded_by or \
                isinstance(node, ir.InstanceSet):
            node = ir.CSG(span=self.span(path), op="union", children=[node])
        node.clipped_by = clips.get("clipped_by")
        node.bounded_by = clips.get("bounded_by")
        return node

    def group(self, parts, d, path, env) -> list:
        """Parts of a construct (a call, an `if`) with `d`'s modifiers: one node takes
        them; at scalar level several nodes become a union that takes them; in a batch
        they are pushed down to each part."""
        if len(parts) == 1 and parts[0].origin is None \
                and not isinstance(parts[0].node, ir.InstanceSet):
            return self.modify(parts, d, path, env)
        if env.n is None and parts:
            wrap = ir.CSG(span=self.span(path), op="union", children=[p.node for p in parts])
            return self.modify([Part(wrap, None, None)], d, path, env)
        return self.modify(parts, d, path, env)

    def check_dimension(self, what: str, dimension: int, path):
        """Refuse a 2D kind (or definition) outside a profile, and a 3D one inside it."""
        here = getattr(self, "dimension", 3)
        if dimension == here:
            return
        if dimension == 2:
            raise ExpandError(f"'{what}' is a 2D shape: it is valid only as the profile of a "
                              "sweep (linear_extrude, rotate_extrude) or inside 2D CSG or "
                              "offset there, not as a solid", self.span(path, key=True))
        raise ExpandError(f"'{what}' is a solid, but a profile is 2D: use 2D shapes (polygon, "
                          "circle, square, offset, projection, slice) and 2D CSG of them here",
                          self.span(path, key=True))

    def in_dimension(self, dimension: int, expand):
        """expand() with objects expected to be of `dimension` (2 inside a profile)."""
        saved = getattr(self, "dimension", 3)
        self.dimension = dimension
        try:
            return expand()
        finally:
            self.dimension = saved

    def _enter_csg(self, path):
        self.csg_depth += 1
        if self.csg_depth > MAX_CSG_NESTING:
            raise LimitError(f"CSG nests deeper than {MAX_CSG_NESTING} levels (through "
                             "templates or definitions)", self.span(path))

    def _count(self, n, path):
        self.instances += n
        if self.instances > self.limits.max_instances:
            raise LimitError(f"the scene makes more than {self.limits.max_instances} objects "
                             "(raise the limit with --max-instances)", self.span(path))

    def _primitive(self, kind: kinds.Kind, a, path, env) -> ir.Node:
        """A registry kind's node: each field converted by its type, then its checks."""
        self._count(env.n or 1, path)
        values = {}
        for f in kind.fields:
            if f.name in a:
                values[f.name] = self.field(f, a[f.name], path + (f.name,), env)
            elif f.required:
                raise ExpandError(f"missing key '{f.name}' in {kind.name}", self.span(path))
            elif f.rank is not None:
                values[f.name] = np.asarray(f.default, dtype=float)
            else:
                values[f.name] = f.default
        for f in kind.fields:
            if f.positive and np.any(values[f.name] <= 0):
                raise ExpandError(f"the {f.positive} must be positive",
                                  self.span(path + (f.name,)))
        if kind.check is not None:
            def fail(message, field=None):
                raise ExpandError(message, self.span(path + (field,) if field else path))
            kind.check(values, fail)
        return kind.node(span=self.span(path[:-1]), **values)

    def field(self, f: kinds.Field, v, path, env):
        """One field's value, converted as its type says."""
        t = f.type
        if t == "number":
            return self.number(v, path, env) if f.per_instance \
                else np.asarray(self.scalar(v, path, env))
        if t == "vector3":
            return self.vector(v, path, env)
        if t == "vector2":
            return self.vector2(v, path, env)
        if t == "vector4":      # the schema gives a list of four numbers
            parts = [self.number(c, path + (i,), env) for i, c in enumerate(v)]
            out = np.stack(np.broadcast_arrays(*parts), axis=-1)
            if not f.per_instance and out.ndim > 1:      # one value for every instance
                raise NeedsLoop
            return out
        if t in ("points2", "points3"):
            pts = self.points(v, path, env, 2 if t == "points2" else 3)
            if not f.per_instance and pts.ndim > 2:     # one value for every instance
                raise NeedsLoop
            return pts
        if t == "bool":
            return bool(v)
        if t == "string":
            return self.string(v["expr"], path + ("expr",), env) if isinstance(v, dict) \
                else str(v)
        if t == "file":
            return self.source_file(f, v, path)
        if t == "faces":
            if any(isinstance(i, Column) for face in v for i in face):
                raise NeedsLoop          # a literal run's column: one polyhedron at a time
            return tuple(tuple(int(i) for i in face) for face in v)   # the schema's 1.0 is 1
        if t == "function":
            from ..scalar_function import checked
            return checked(str(v), self._expr_span(path, str(v)), env.names, f.variables)
        if t == "variants":
            return self._variants(f, v, path, env)
        if t == "paths":
            if isinstance(v, str):
                return self.index_lists(v, path, env)
            return tuple(tuple(int(k) for k in p) for p in v)
        if t in ("child", "children", "profile"):
            if t != "children" and env.n is not None:
                raise NeedsLoop        # a sweep's profile is evaluated member by member
            items = [v] if t != "children" else v
            parts = self.in_dimension(2 if t == "profile" else 3, lambda: [
                p for i, c in enumerate(items)
                for p in self.parts(c, path + ((i,) if t == "children" else ()), env)])
            if any(p.origin is not None for p in parts):
                raise NeedsLoop
            nodes = [p.node for p in parts]
            if t == "children":
                return nodes
            return nodes[0] if len(nodes) == 1 else \
                ir.CSG(span=self.span(path), op="union", children=nodes)
        raise AssertionError(t)

    def source_file(self, f: kinds.Field, name, path):
        """A file field: the file read once, through the scene's Sources (inside its folder
        tree, size-limited, recorded as a dependency), as a SourceFile."""
        span = self.span(path)
        sources = self.doc.sources
        if sources is None:
            raise ExpandError(f"'{name}': a scene given as text cannot read files; load it "
                              "from a file", span)
        if f.library and "/" not in name and "\\" not in name and not os.path.exists(
                os.path.join(os.path.dirname(os.path.abspath(self.doc.file)), name)):
            return sources.read_library(name, f.library, span)
        return sources.file(name, relative_to=self.doc.file, span=span)

    def _variants(self, f: kinds.Field, items, path, env) -> list:
        """A list of one-key mappings {tag: {sub-fields}} -> [(tag, values), ...]."""
        tags = dict(f.variants)
        out = []
        for i, item in enumerate(items):
            (tag, a), = item.items()
            here = path + (i, tag)
            values = {}
            for sub in tags[tag]:
                if sub.name in a:
                    val = self.field(sub, a[sub.name], here + (sub.name,), env)
                    if sub.rank is not None and np.ndim(val) > sub.rank:
                        raise NeedsLoop      # one value per instance: member by member
                elif sub.required:
                    raise ExpandError(f"missing key '{sub.name}' in {tag}", self.span(here))
                else:
                    val = np.asarray(sub.default, dtype=float) if sub.rank is not None \
                        else sub.default
                if sub.positive and np.any(np.asarray(val) <= 0):
                    raise ExpandError(f"the {sub.positive} must be positive",
                                      self.span(here + (sub.name,)))
                values[sub.name] = val
            out.append((tag, values))
        return out

    def _branch(self, d, path, cond) -> str | None:
        branch = "then" if cond != 0 else "else"
        if "then" not in d:
            raise ExpandError("an 'if' needs a 'then'", self.span(path))
        return branch if branch in d else None

    def _if(self, d, path, env) -> list:
        cond = self.number(d["if"], path + ("if",), env)
        if cond.ndim == 0 or np.all(cond == cond[0]):
            branch = self._branch(d, path, cond if cond.ndim == 0 else cond[0])
            parts = self.parts(d[branch], path + (branch,), env) if branch else []
        else:          # the condition differs per instance: each branch takes its members
            self._branch(d, path, 1)
            parts = []
            for branch, mask in (("then", cond != 0), ("else", cond == 0)):
                if branch in d and mask.any():
                    idx = np.nonzero(mask)[0]
                    parts += reindexed(self.parts(d[branch], path + (branch,),
                                                  gather_env(env, idx)), idx)
        if not any(k in d for k in MODIFIERS):
            return parts
        return self.group(parts, d, path, env)
