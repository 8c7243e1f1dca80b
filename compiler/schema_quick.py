"""A small document's validity under the scene schema, worked out in Python.

jsonschema-rs costs a small scene about 20 ms before it says anything (its import pulls
in socket, urllib and email; its validator is built from the whole schema), several
times what walking a small document through the schema costs in Python. `QuickCheck`
walks it with python-jsonschema's meaning of each keyword (Draft 2020-12, no format
checks, the regexes as `schema._for_python` gives them to python-jsonschema), so what
it finds valid, the reference validator finds valid too.

It answers True (valid), False (invalid) or None (undecided): a keyword or a value it
does not handle (anything but the plain JSON types, a float that is not finite, a
non-string key, uniqueItems over non-strings), or more work than `budget` steps. The
caller then asks jsonschema-rs and the reference validator, as it would without it.
"""
from __future__ import annotations

import math
import re

# Keywords that say nothing about validity here (format is not checked: no format checker).
_ANNOTATIONS = frozenset(("title", "description", "default", "examples", "$comment",
                          "deprecated", "readOnly", "writeOnly", "$schema", "$defs",
                          "definitions", "format", "contentMediaType", "contentEncoding",
                          "then", "else", "markdownDescription"))
_HANDLED = frozenset((
    "$ref", "type", "enum", "anyOf", "oneOf", "allOf", "not", "if",
    "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
    "minLength", "maxLength", "pattern",
    "items", "prefixItems", "minItems", "maxItems", "uniqueItems",
    "properties", "patternProperties", "additionalProperties", "required",
    "propertyNames", "minProperties", "maxProperties", "dependentRequired")) | _ANNOTATIONS

# python-jsonschema's type names -> the plain types of a loaded document (bool apart).
_SIMPLE_TYPES = {"object": dict, "array": list, "string": str, "null": type(None)}


class _Undecided(Exception):
    pass


class QuickCheck:
    """`check(data, ref=None)`: True, False or None (see the module's docstring)."""

    def __init__(self, root: dict, python_regex, budget: int = 10_000):
        self.root = root
        self.python_regex = python_regex     # an ECMA-262 pattern as python-jsonschema reads it
        self.budget = budget
        self.steps = 0
        self.regexes: dict = {}
        self.refs: dict = {}

    def check(self, data, ref: str | None = None):
        try:
            schema = self.root if ref is None else self._resolve(ref)
        except _Undecided:
            return None
        return self.check_part(schema, data)

    def check_part(self, schema, data):
        """`check` under `schema`, a part of the root (its references resolve there)."""
        # threads sharing the budget can only make an answer undecided, never wrong
        self.steps = self.budget
        try:
            return self._valid(schema, data)
        except (_Undecided, RecursionError):
            return None

    def _resolve(self, ref):
        if ref not in self.refs:
            node = resolve_pointer(self.root, ref)
            if node is None:
                raise _Undecided(ref)
            self.refs[ref] = node
        return self.refs[ref]

    def _search(self, pattern: str, text: str) -> bool:
        regex = self.regexes.get(pattern)
        if regex is None:
            regex = self.regexes[pattern] = re.compile(self.python_regex(pattern))
        return regex.search(text) is not None

    def _valid(self, schema, x) -> bool:
        if schema is True:
            return True
        if schema is False:
            return False
        self.steps -= 1
        if self.steps < 0 or not isinstance(schema, dict):
            raise _Undecided("over budget" if self.steps < 0 else "not a schema")
        t = type(x)
        if t is float and not math.isfinite(x):
            raise _Undecided("not finite")
        if t not in (dict, list, str, bool, int, float, type(None)):
            raise _Undecided(t.__name__)
        for k in schema:
            if k not in _HANDLED and not (k == "$id" and schema is self.root):
                raise _Undecided(k)   # a nested $id would move where references resolve
        if "$ref" in schema and not self._valid(self._resolve(schema["$ref"]), x):
            return False
        if "type" in schema and not _is_type(x, t, schema["type"]):
            return False
        if "enum" in schema and not _in_enum(x, t, schema["enum"]):
            return False
        if t is int or t is float:
            if not _in_bounds(x, schema):
                return False
        elif t is str:
            if len(x) < schema.get("minLength", 0) or len(x) > schema.get("maxLength", len(x)):
                return False
            if "pattern" in schema and not self._search(schema["pattern"], x):
                return False
        elif t is list:
            if not self._valid_array(schema, x):
                return False
        elif t is dict:
            if not self._valid_object(schema, x):
                return False
        if "allOf" in schema and not all(self._valid(s, x) for s in schema["allOf"]):
            return False
        if "anyOf" in schema and not self._count(schema["anyOf"], x, stop_at=1):
            return False
        if "oneOf" in schema and self._count(schema["oneOf"], x, stop_at=2) != 1:
            return False
        if "not" in schema and self._valid(schema["not"], x):
            return False
        if "if" in schema:
            branch = "then" if self._valid(schema["if"], x) else "else"
            if branch in schema and not self._valid(schema[branch], x):
                return False
        return True

    def _count(self, schemas, x, stop_at: int) -> int:
        """How many of `schemas` hold for x, counting up to `stop_at`; undecided only if
        a subschema is undecided and the count could still change the outcome."""
        found, undecided = 0, None
        for s in schemas:
            try:
                found += self._valid(s, x)
            except _Undecided as e:
                if self.steps < 0:
                    raise
                undecided = e
            if found >= stop_at:
                break
        if undecided is not None and found < stop_at:
            raise undecided
        return found

    def _valid_array(self, schema, x: list) -> bool:
        if len(x) < schema.get("minItems", 0) or len(x) > schema.get("maxItems", len(x)):
            return False
        if schema.get("uniqueItems") is True and len(x) > 1:
            if not all(type(v) is str for v in x):
                raise _Undecided("uniqueItems")
            if len(set(x)) != len(x):
                return False
        prefix = schema.get("prefixItems", [])
        for s, v in zip(prefix, x):
            if not self._valid(s, v):
                return False
        if "items" in schema:
            items = schema["items"]
            for v in x[len(prefix):]:
                if not self._valid(items, v):
                    return False
        return True

    def _valid_object(self, schema, x: dict) -> bool:
        for key in x:
            if type(key) is not str:
                raise _Undecided("a key that is not a string")
        if len(x) < schema.get("minProperties", 0) \
                or len(x) > schema.get("maxProperties", len(x)):
            return False
        if "required" in schema and any(r not in x for r in schema["required"]):
            return False
        for key, needs in schema.get("dependentRequired", {}).items():
            if key in x and any(r not in x for r in needs):
                return False
        if "propertyNames" in schema and \
                not all(self._valid(schema["propertyNames"], key) for key in x):
            return False
        properties = schema.get("properties", {})
        patterns = schema.get("patternProperties", {})
        extra = schema.get("additionalProperties", True)
        for key, value in x.items():
            matched = False
            if key in properties:
                matched = True
                if not self._valid(properties[key], value):
                    return False
            for pattern, s in patterns.items():
                if self._search(pattern, key):
                    matched = True
                    if not self._valid(s, value):
                        return False
            if not matched and not self._valid(extra, value):
                return False
        return True


def resolve_pointer(root: dict, ref):
    """The part of `root` a `$ref` of the form `#/a/b` names, or None (another form of
    reference, or a name that is not there)."""
    if not isinstance(ref, str) or not ref.startswith("#/"):
        return None
    node = root
    for part in ref[2:].split("/"):
        part = part.replace("~1", "/").replace("~0", "~")
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def _is_type(x, t, types) -> bool:
    for name in (types if isinstance(types, list) else (types,)):
        if name in _SIMPLE_TYPES:
            if t is _SIMPLE_TYPES[name]:
                return True
        elif name == "boolean":
            if t is bool:
                return True
        elif name == "number":
            if t is int or t is float:
                return True
        elif name == "integer":      # Draft 2020-12: a float with no fraction is an integer
            if t is int or (t is float and x.is_integer()):
                return True
        else:
            raise _Undecided(f"type {name!r}")
    return False


def _in_enum(x, t, values) -> bool:
    """python-jsonschema's enum (its `equal`): a string equals only a string, a boolean
    only the same boolean, a number an equal number (1 == 1.0)."""
    if t is list or t is dict:
        raise _Undecided("enum of a container")
    for v in values:
        tv = type(v)
        if t is str or tv is str:
            hit = t is tv and v == x
        elif t is bool or tv is bool:
            hit = v is x
        else:
            hit = tv is not list and tv is not dict and v == x
        if hit:
            return True
    return False


def _in_bounds(x, schema) -> bool:
    return not ("minimum" in schema and x < schema["minimum"]
                or "maximum" in schema and x > schema["maximum"]
                or "exclusiveMinimum" in schema and x <= schema["exclusiveMinimum"]
                or "exclusiveMaximum" in schema and x >= schema["exclusiveMaximum"])
