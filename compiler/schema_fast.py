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
