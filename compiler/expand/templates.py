"""Definitions and templates: named objects shared by reference, calls with arguments,
and sibling calls of one template in a union expanded together as one batch."""
from __future__ import annotations

import numpy as np

from .. import ir
from ..kinds import REQUIRED
from ..diagnostics import ExpandError, LimitError, did_you_mean
from ..expr import Value
from ..schema import validate_node
from .generators import MAX_CSG_NESTING, Part, csg_depth, leaves
from .values import Env, NeedsLoop, Scope


class ObjectArgument:
    """An object given as a template argument: its mapping, document path and scope."""

    __slots__ = ("d", "path", "env")

    def __init__(self, d, path, env):
        self.d, self.path, self.env = d, path, env


class Templates:
    """Definition uses and template calls (mixed into the Expander)."""

    def def_path(self, name) -> tuple:
        """The document path of definition `name` (in an imported file: led by its Document)."""
        return self.def_origin.get(name, ()) + ("define", name)

    def _def_parts(self, name):
        """(params dict name->default or REQUIRED, body mapping, body path) of a definition."""
        src = self.defs_src[name]
        path = self.def_path(name)
        if not isinstance(src, dict):
            raise ExpandError(f"definition '{name}' must be a mapping", self.span(path))
        if "params" not in src:
            return None, src, path
        p = src["params"]
        if isinstance(p, list):
            for i, pn in enumerate(p):
                if not isinstance(pn, str) or not pn.isidentifier():
                    raise ExpandError("a param is a name", self.span(path + ("params", i)))
            params = {pn: REQUIRED for pn in p}
        elif isinstance(p, dict):
            params = dict(p)
        else:
            raise ExpandError("params is a list of names or a mapping of defaults",
                              self.span(path + ("params",)))
        body = {k: v for k, v in src.items() if k != "params"}
        if "body" in body and len(body) == 1:
            return params, body["body"], path + ("body",)
        return params, body, path

    def _bind(self, name, params, args, path, env, calls: int) -> dict:
        """Check and evaluate a template call's arguments -> the body's names."""
        args = args or {}
        if not isinstance(args, dict):
            raise ExpandError(f"the arguments of '{name}' are a mapping of param: value",
                              self.span(path + (name,)))
        for k in args:
            if k not in params:
                raise ExpandError(f"'{name}' has no param '{k}'{did_you_mean(k, params)}",
                                  self.span(path + (name, k), key=True))
        self.calls += calls
        call_span = self.span(path + (name,), key=True)
        if self.calls > self.limits.max_calls:
            raise LimitError(f"more than {self.limits.max_calls} template calls "
                             "(runaway recursion? raise the limit with --max-calls)", call_span)
        if env.depth >= self.limits.max_depth:
            raise LimitError(f"template calls nest deeper than {self.limits.max_depth} levels "
                             "(a recursion without a base case? raise with --max-depth)",
                             call_span)
        names = Scope(self.global_names)
        for pn, default in params.items():
            if pn in args:
                names[pn] = self.argument(args[pn], path + (name, pn), env)
            elif default is REQUIRED:
                raise ExpandError(f"missing argument '{pn}' in the call of '{name}'", call_span)
            else:
                names[pn] = self.argument(default, self.def_path(name) + ("params", pn),
                                          Env(Scope(self.global_names)))
        return names

    def argument(self, v, path, env) -> Value:
        """A template argument: a value, or an object (a mapping whose key is an object
        kind, a definition or an object param), which the body uses by the param's name
        as it would a definition (`Stuff:`), expanded where the call wrote it."""
        if isinstance(v, dict) and any(self.is_object_key(k, env) for k in v):
            return Value("object", ObjectArgument(v, path, env))
        return self.value(v, path, env, lists=True)

    def is_object_key(self, k, env) -> bool:
        """Whether key k of an object mapping names its kind: an object kind, a
        definition, or an object param of a template in scope."""
        from .objects import kind_names
        o = env.names.get(k) if isinstance(k, str) else None
        return (o is not None and o.kind == "object") or k in kind_names() or k in self.defs_src

    def object_param(self, name, d, path, env) -> list:
        """Parts of a use of object param `name` in a template body, with d's modifiers."""
        arg = env.names[name].a
        if env.depth >= self.limits.max_depth:
            raise LimitError(f"object params nest deeper than {self.limits.max_depth} levels",
                             self.span(path + (name,), key=True))
        if d[name] is not None:
            raise ExpandError(f"'{name}' is an object param: it takes no arguments",
                              self.span(path + (name,)))
        parts = self.parts(arg.d, arg.path, arg.env.child(arg.env.names, n=env.n,
                                                          depth=env.depth + 1))
        return self.group(parts, d, path, env)

    def call(self, name, d, path, env) -> list:
        """Parts of a use of definition `name` with the modifiers of mapping `d`."""
        params, body, bpath = self._def_parts(name)
        args = d[name]
        if params is None:
            if args:
                k = next(iter(args)) if isinstance(args, dict) else name
                raise ExpandError(f"definition '{name}' takes no arguments",
                                  self.span(path + (name, k), key=True))
            definition = self._definition(name, body, bpath, path)
            self.check_dimension(name, definition.dimension, path + (name,))
            self._count_use(definition, path, env)
            node = ir.Use(span=self.span(path), definition=definition)
            return self.modify([Part(node, env.n, None)], d, path, env)
        names = self._bind(name, params, args, path, env, env.n or 1)
        self._validated_body(name, body, bpath)
        parts = self.parts(body, bpath, env.child(names, depth=env.depth + 1))
        if len(parts) == 1 and parts[0].origin is None \
                and not isinstance(parts[0].node, ir.InstanceSet):
            parts[0].node.span = self.span(path)  # the call site is the user's line for it
        return self.group(parts, d, path, env)

    def _validated_body(self, name, body, bpath):
        key = ("validated", name)
        if key not in self._seen:
            doc = self.doc_of(bpath)
            validate_node(doc, body, bpath[1:] if doc is not self.doc else bpath)
            self._seen[key] = True

    def _definition(self, name, body, bpath, use_path) -> ir.Definition:
        if name in self.definitions:
            return self.definitions[name]
        if ("expanding", name) in self._seen:
            raise ExpandError(f"definition '{name}' uses itself; a recursive definition "
                              "needs params and a condition", self.span(use_path))
        self._seen[("expanding", name)] = True
        self._validated_body(name, body, bpath)
        # The body is built once but counted at every use (_count_use), so neither its
        # objects nor the CSG around the first use count here.
        saved = self.instances, self.csg_depth
        self.csg_depth = 0
        try:
            nodes = self.node(body, bpath, Env(Scope(self.global_names)))
        finally:
            self.instances, self.csg_depth = saved
        node = nodes[0] if len(nodes) == 1 else ir.CSG(span=self.span(bpath), op="union",
                                                      children=nodes)
        d = ir.Definition(name=name, body=node, span=self.span(bpath),
                          dimension=getattr(self, "dimension", 3))
        self._def_sizes[name] = (leaves(node, self._def_sizes), csg_depth(node, self._def_sizes))
        self.definitions[name] = d
        return d

    def _count_use(self, d: ir.Definition, path, env):
        """Count a use of a definition as all the objects it stands for, and its nesting."""
        count, depth = self._def_sizes[d.name]
        uses = env.n or 1
        self.instances += count * uses
        if self.instances > self.limits.max_instances:
            these = f"these {uses} uses bring" if uses > 1 else "this use brings"
            raise LimitError(f"'{d.name}' stands for {count} objects: {these} the scene to "
                             f"more than the limit of {self.limits.max_instances} objects "
                             "(raise it with --max-instances)", self.span(path))
        if self.csg_depth + depth > MAX_CSG_NESTING:
            raise LimitError(f"CSG nests deeper than {MAX_CSG_NESTING} levels here (through "
                             f"the definition '{d.name}')", self.span(path))

    def call_groups(self, items) -> dict:
        """{first index: indices} of union members that are bare calls of one template."""
        by_name: dict = {}
        for i, c in enumerate(items):
            if isinstance(c, dict) and len(c) == 1:
                (name, args), = c.items()
                if name in self.defs_src and (args is None or isinstance(args, dict)) \
                        and isinstance(self.defs_src[name], dict) and "params" in self.defs_src[name]:
                    by_name.setdefault(name, []).append(i)
        return {g[0]: g for g in by_name.values() if len(g) > 1}

    def grouped_call(self, items, group, path, env) -> list:
        """k sibling calls of one template, expanded as one batch of k*n."""
        n = env.n or 1
        name = next(iter(items[group[0]]))
        params, body, bpath = self._def_parts(name)
        bound = [self._bind(name, params, items[j][name], path + (j,), env, n) for j in group]
        names = Scope(self.global_names)
        for pn in params:
            vals = [b[pn] for b in bound]
            if any(v.kind not in ("number", "vector3") or v.vec != vals[0].vec for v in vals):
                raise NeedsLoop  # a number here, a vector there: let each call report
            shape = (n, 3) if vals[0].vec else (n,)
            names[pn] = Value(vals[0].vec,
                              np.concatenate([np.broadcast_to(v.a, shape) for v in vals]))
        self._validated_body(name, body, bpath)
        parts = self.parts(body, bpath, Env(names, n * len(group), env.depth + 1))
        member = np.tile(np.arange(n), len(group))
        return [Part(p.node, p.count, member if p.origin is None else member[p.origin])
                for p in parts]
