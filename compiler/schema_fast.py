"""Fast JSON Schema checks that leave the diagnostics exactly as python-jsonschema gives them.

- `compiled_check(schema)`: a function data -> True when jsonschema-rs (compiled, in
  Rust) finds the data valid; False when it does not, or cannot tell.
- `reference_validator(schema, root)`: python-jsonschema's Draft 2020-12 validator
  whose `items` keyword skips the items jsonschema-rs finds valid and, outside
  anyOf/oneOf (whose errors keep every branch's errors as context), stops at the first
  bad item: the items after it stand later in the file, and only the problem that
  stands first is reported.

jsonschema-rs is trusted only to say "valid"; everything it rejects or cannot convert
(NaN, integers beyond 64 bits, strings that are not valid Unicode) is decided by
python-jsonschema, so a disagreement can cost time but never change a diagnostic.
"""
from __future__ import annotations

# Lists shorter than this are validated as they are (building a compiled check for
# every small array schema would cost more than it saves).
MIN_LIST = 16

# Positional reasoning (later items stand later in the file) is sound for these
# keywords; a schema using others that look at sibling results is validated plainly.
_UNSUPPORTED = ("unevaluatedItems", "unevaluatedProperties", "$dynamicRef", "$recursiveRef")


def compiled_check(schema: dict):
    """A function data -> bool: True only if jsonschema-rs finds `data` valid."""
    try:
        import jsonschema_rs
        validator = jsonschema_rs.Draft202012Validator(schema)
    except Exception:   # not installed, or a schema it cannot compile: always ask the reference
        return lambda data: False

    def check(data) -> bool:
        try:
            return validator.is_valid(data)
        except Exception:   # a value jsonschema-rs cannot represent
            return False
    return check


def reference_validator(schema: dict, root: dict, compiled_root: dict | None = None,
                        twins: dict | None = None):
    """python-jsonschema's validator for `schema`, skipping items jsonschema-rs finds valid.

    When `schema` was adapted for Python (its regexes), `compiled_root` is the original
    root and `twins` maps id() of each of `schema`'s mappings to the original one: the
    item checks are compiled from those.
    """
    import jsonschema   # imported only when a document has a problem: it is slow to import
    from jsonschema import _keywords

    base = jsonschema.Draft202012Validator
    if _uses(root, _UNSUPPORTED) or _nested_ids(root):
        return base(schema)
    ecma = root if compiled_root is None else compiled_root
    state = {"alternatives": 0}
    item_checks: dict = {}

    def item_check(items):
        key = id(items)
        if key not in item_checks:
            source = (twins or {}).get(key, items)
            sub = dict(source) if isinstance(source, dict) else {}
            sub.update({"$schema": ecma.get("$schema"), "$defs": ecma.get("$defs", {})})
            if "$id" in ecma:
                sub["$id"] = ecma["$id"]
            item_checks[key] = (items, compiled_check(sub))
        return item_checks[key][1]

    def items(validator, items, instance, schema):
        if not isinstance(items, dict) or not validator.is_type(instance, "array") \
                or len(instance) < MIN_LIST:
            yield from _keywords.items(validator, items, instance, schema)
            return
        check = item_check(items)
        for index in range(len(schema.get("prefixItems", [])), len(instance)):
            item = instance[index]
            if check(item):
                continue
            errors = list(validator.descend(instance=item, schema=items, path=index))
            yield from errors
            if errors and not state["alternatives"]:
                return

    def alternatives(keyword):
        def run(validator, value, instance, schema):
            state["alternatives"] += 1
            try:
                errors = list(keyword(validator, value, instance, schema))
            finally:
                state["alternatives"] -= 1
            yield from errors
        return run

    cls = jsonschema.validators.extend(base, {"items": items,
                                              "anyOf": alternatives(_keywords.anyOf),
                                              "oneOf": alternatives(_keywords.oneOf)})
    return cls(schema)


def _walk(node):
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, dict):
            yield n
            stack.extend(n.values())
        elif isinstance(n, list):
            stack.extend(n)


def _uses(schema, keywords) -> bool:
    return any(k in n for n in _walk(schema) for k in keywords)


def _nested_ids(schema) -> bool:
    """True when a subschema declares its own $id or $anchor (refs would resolve differently)."""
    return any(("$id" in n or "$anchor" in n or "$dynamicAnchor" in n) and n is not schema
               for n in _walk(schema))


class Undecided(Exception):
    """A schema keyword whose outcome on varying numbers `ColumnCheck` does not work out."""


# Keywords that say nothing about validity; those that look at one type of instance only.
_ANNOTATIONS = frozenset(("title", "description", "default", "examples", "$comment", "deprecated",
                          "readOnly", "writeOnly", "$schema", "$defs", "definitions",
                          "format", "contentMediaType", "contentEncoding"))
_OWN = {
    "number": frozenset(("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
                         "multipleOf")),
    "string": frozenset(("minLength", "maxLength", "pattern")),
    "array": frozenset(("items", "prefixItems", "minItems", "maxItems", "uniqueItems",
                        "contains", "minContains", "maxContains", "unevaluatedItems")),
    "object": frozenset(("properties", "patternProperties", "additionalProperties", "required",
                         "propertyNames", "minProperties", "maxProperties",
                         "dependentRequired", "dependentSchemas", "unevaluatedProperties")),
}
_ANY_TYPE = frozenset(("$ref", "type", "anyOf", "oneOf", "allOf"))
_WORKED_OUT = _ANY_TYPE | frozenset((
    "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "items", "prefixItems",
    "minItems", "maxItems", "properties", "patternProperties", "additionalProperties",
    "required", "propertyNames", "minProperties", "maxProperties", "dependentRequired"))
_BOUNDS = (("minimum", "greater_equal"), ("maximum", "less_equal"),
           ("exclusiveMinimum", "greater"), ("exclusiveMaximum", "less"))


class ColumnCheck:
    """Validity under a JSON Schema of many values of one shape that differ only in their
    numbers (the items of one skeleton of a literal list), worked out once per shape
    and checked on the number columns with numpy.

    `valid(schema, value, columns)`: `value` is one of the items (its structure, keys
    and strings are every item's); `columns[k]` holds number k of `value` (in document
    order) for every item. Returns True, False or a bool array over the items. Parts of
    `value` holding no number are the same in every item and are decided by `quick`
    (schema_quick) or else jsonschema-rs; at a number, the type and bounds the schema gives there are checked
    on its column. A keyword it does not work out on varying numbers (enum, const, not,
    if, multipleOf, uniqueItems, contains, dependentSchemas, unevaluated*, a reference
    outside the document, an unknown keyword) raises Undecided: the caller then
    validates the items one by one.
    """

    def __init__(self, root: dict, quick=None):
        self.root = root
        self.quick = quick          # a schema_quick.QuickCheck of `root`, asked first
        self.compiled: dict = {}
        self.matches: dict = {}

    def valid(self, schema, value, columns):
        if _count_numbers(value) != len(columns):
            raise Undecided("the value's numbers and the columns differ")
        return self._walk(schema, value, columns, 0, 0)

    def _constant(self, schema, value) -> bool:
        """Validity of a part without numbers (the same in every item)."""
        if schema is True or schema is False:
            return schema
        if self.quick is not None:
            answer = self.quick.check_part(schema, value)
            if answer is not None:
                return answer
        key = id(schema)        # the entry keeps `schema` alive: its id stays its own
        if key not in self.compiled:
            sub = dict(schema)
            sub.update({"$schema": self.root.get("$schema"), "$defs": self.root.get("$defs", {})})
            if "$id" in self.root:
                sub["$id"] = self.root["$id"]
            try:
                import jsonschema_rs
                self.compiled[key] = (schema, jsonschema_rs.Draft202012Validator(sub))
            except Exception as e:   # not installed, or a schema it cannot compile
                raise Undecided(str(e)) from None
        try:
            return bool(self.compiled[key][1].is_valid(value))
        except Exception as e:       # a value it cannot represent
            raise Undecided(str(e)) from None

    def _matches(self, pattern: str, name: str) -> bool:
        """Whether the ECMA-262 regex `pattern` (of patternProperties) finds `name`."""
        if (pattern, name) not in self.matches:
            self.matches[pattern, name] = not self._constant(
                {"patternProperties": {pattern: False}}, {name: 0})
        return self.matches[pattern, name]

    def _resolve(self, ref: str):
        from .schema_quick import resolve_pointer

        node = resolve_pointer(self.root, ref)
        if node is None:
            raise Undecided(ref)
        return node

    def _walk(self, schema, value, columns, first: int, depth: int):
        import numpy as np

        if depth > 100:
            raise Undecided("nested too deep")
        if _count_numbers(value) == 0:
            return self._constant(schema, value)
        if schema is True or schema is False:
            return schema
        if not isinstance(schema, dict):
            raise Undecided("not a schema")
        t = type(value)
        kind = "number" if t is int or t is float else "array" if t is list else "object"
        for k in schema:
            if k in _ANNOTATIONS or k in _ANY_TYPE:
                continue
            if k in _OWN[kind] and k in _WORKED_OUT:
                continue
            if any(k in own for name, own in _OWN.items() if name != kind):
                continue          # a keyword for another type of instance: it holds
            raise Undecided(k)
        ok = True
        if "$ref" in schema:
            ok = _and(ok, self._walk(self._resolve(schema["$ref"]), value, columns, first,
                                     depth + 1))
        if "type" in schema:
            types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
            if kind == "number" and "number" not in types:
                column = columns[first]
                ok = _and(ok, (np.floor(column) == column) if "integer" in types else False)
            elif kind != "number" and kind not in types:
                ok = False
        for k in ("allOf", "anyOf", "oneOf"):
            if k in schema:
                results = [self._walk(s, value, columns, first, depth + 1) for s in schema[k]]
                ok = _and(ok, _combine(k, results, len(columns[first])))
        if kind == "number":
            column = columns[first]
            ok = _and(ok, np.isfinite(column))
            for k, compare in _BOUNDS:
                if k in schema:
                    ok = _and(ok, getattr(np, compare)(column, schema[k]))
        elif kind == "array":
            if len(value) < schema.get("minItems", 0) or len(value) > schema.get("maxItems",
                                                                                 len(value)):
                ok = False
            prefix = schema.get("prefixItems", [])
            at = first
            for i, v in enumerate(value):
                s = prefix[i] if i < len(prefix) else schema.get("items", True)
                ok = _and(ok, self._walk(s, v, columns, at, depth + 1))
                at += _count_numbers(v)
        else:
            if any(r not in value for r in schema.get("required", ())) \
                    or len(value) < schema.get("minProperties", 0) \
                    or len(value) > schema.get("maxProperties", len(value)) \
                    or any(r not in value for k, needs in schema.get("dependentRequired",
                                                                     {}).items()
                           if k in value for r in needs) \
                    or ("propertyNames" in schema and not all(
                        self._constant(schema["propertyNames"], k) for k in value)):
                ok = False
            properties = schema.get("properties", {})
            patterns = schema.get("patternProperties", {})
            at = first
            for name, v in value.items():
                applies = [properties[name]] if name in properties else []
                applies += [s for p, s in patterns.items() if self._matches(p, name)]
                if not applies and "additionalProperties" in schema:
                    applies = [schema["additionalProperties"]]
                for s in applies:
                    ok = _and(ok, self._walk(s, v, columns, at, depth + 1))
                at += _count_numbers(v)
        return ok


def _and(a, b):
    if a is True:
        return b
    if b is True:
        return a
    if a is False or b is False:
        return False
    return a & b


def _combine(keyword: str, results: list, count: int):
    import numpy as np

    if all(r is True or r is False for r in results):
        flags = [bool(r) for r in results]
        return all(flags) if keyword == "allOf" else any(flags) if keyword == "anyOf" \
            else sum(flags) == 1
    stacked = np.array([np.broadcast_to(np.asarray(r, bool), (count,)) for r in results])
    if keyword == "allOf":
        return stacked.all(axis=0)
    if keyword == "anyOf":
        return stacked.any(axis=0)
    return stacked.sum(axis=0) == 1


def _count_numbers(value) -> int:
    t = type(value)
    if t is int or t is float:
        return 1
    if t is list:
        return sum(map(_count_numbers, value))
    if t is dict:
        return sum(map(_count_numbers, value.values()))
    return 0
