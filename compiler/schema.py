"""JSON Schema validation (schemas/scene.schema.json) -> diagnostics at the user's line.

A small document is checked in Python (compiler/schema_quick.py: importing jsonschema-rs
and building its validator cost more than the whole check); a bigger one, or one the
quick check cannot decide, by jsonschema-rs, a compiled validator, in one call. Only
when they find a problem does the reference validator (python-jsonschema) look for the
diagnostic, and it too skips what jsonschema-rs finds valid: the items of a long list
that are valid, and, outside anyOf/oneOf, every item after the first bad one (they
stand later in the file, and the diagnostic is the problem that stands first).
Whatever jsonschema-rs cannot check (NaN, huge integers, odd strings) or rejects, the
reference validator decides, so the diagnostics are the same as without it.
"""
from __future__ import annotations

import json
import os
from functools import lru_cache

from . import schemas
from .diagnostics import SchemaError, did_you_mean, format_path
from .loader import Document


@lru_cache(maxsize=1)
def scene_schema() -> dict:
    """The scene language's JSON Schema (draft 2020-12), as a dict."""
    # a plain read: importlib.resources costs more to import than the whole read
    with open(os.path.join(os.path.dirname(schemas.__file__), "scene.schema.json"),
              encoding="utf-8") as f:
        return json.loads(f.read())


def schema_text() -> str:
    """The schema as pretty-printed JSON, for `gencompile schema`."""
    return json.dumps(scene_schema(), indent=2) + "\n"


def _python_regex(pattern: str) -> str:
    """A JSON Schema (ECMA-262) regex for Python's `re.search`: ECMA's final `$` is the
    end of the text, Python's also matches before a trailing newline (`'ball\\n'`)."""
    if pattern.endswith("$") and not pattern.endswith("\\$"):
        return pattern[:-1] + r"\Z"
    return pattern


def _for_python(node):
    """The schema with every `pattern` and `patternProperties` key made exact for Python."""
    if isinstance(node, list):
        return [_for_python(x) for x in node]
    if not isinstance(node, dict):
        return node
    out = {}
    for k, v in node.items():
        if k == "pattern" and isinstance(v, str):
            out[k] = _python_regex(v)
        elif k == "patternProperties" and isinstance(v, dict):
            out[k] = {_python_regex(p): _for_python(s) for p, s in v.items()}
        else:
            out[k] = _for_python(v)
    return out


def _pair_up(python, original, twins: dict) -> dict:
    """Map id() of each mapping of the Python-regex schema to the same mapping of the
    original (`_for_python` keeps the shape and the key order)."""
    if isinstance(python, dict):
        twins[id(python)] = original
        for p, o in zip(python.values(), original.values()):
            _pair_up(p, o, twins)
    elif isinstance(python, list):
        for p, o in zip(python, original):
            _pair_up(p, o, twins)
    return twins


@lru_cache(maxsize=1)
def _python_schema() -> tuple[dict, dict]:
    """The schema for python-jsonschema, and its mappings' twins for jsonschema-rs."""
    python = _for_python(scene_schema())
    return python, _pair_up(python, scene_schema(), {})


def _schema_for(schema: dict, ref: str | None) -> dict:
    if ref is None:
        return schema
    return {"$schema": schema["$schema"], "$defs": schema["$defs"], "$ref": ref}


@lru_cache(maxsize=4)
def _validator(ref: str | None = None):
    from .schema_fast import reference_validator

    python, twins = _python_schema()
    # jsonschema-rs reads ECMA-262 regexes: its item checks are built from the original.
    return reference_validator(_schema_for(python, ref), python,
                               compiled_root=scene_schema(), twins=twins)


@lru_cache(maxsize=1)
def _quick():
    from .schema_quick import QuickCheck

    return QuickCheck(scene_schema(), _python_regex)


@lru_cache(maxsize=4)
def _fast(ref: str | None = None):
    from .schema_fast import compiled_check

    return compiled_check(_schema_for(scene_schema(), ref))


def validate(doc: Document) -> None:
    """Raise SchemaError for the most relevant problem in the whole document."""
    if getattr(doc, "literal_lists", None):    # long literal lists: by skeleton and column
        from .literal_text import checked
        if checked(doc, _known_valid, scene_schema(), _quick()):
            return
    _check(doc, doc.data, (), None)


def _known_valid(data, ref: str | None = None) -> bool:
    """True when `data` is valid under the schema at `ref`: the quick check's answer, or
    jsonschema-rs's where it cannot tell (False: invalid, or not known to be valid)."""
    quick = _quick().check(data, ref)
    return quick if quick is not None else _fast(ref)(data)


def validate_library(doc: Document) -> None:
    """Validate an imported file (define, materials, functions, params, import)."""
    _check(doc, doc.data, (), "#/$defs/library")


def validate_node(doc: Document, data, path: tuple) -> None:
    """Validate one object node (a definition body) found at `path`."""
    _check(doc, data, path, "#/$defs/node")


def _check(doc: Document, data, base: tuple, ref):
    if data is doc.data and getattr(doc, "literal_lists", None):
        from .literal_text import make_plain    # every check but `checked` sees plain lists
        make_plain(doc)
    if not isinstance(data, dict):
        raise SchemaError(f"expected a mapping here, found {_describe(data)}"
                          + (" (a scene file is a mapping with 'objects', 'camera', ...)"
                             if not base else ""), doc.span(base))
    if _known_valid(data, ref):
        return
    errors = list(_validator(ref).iter_errors(data))
    if not errors:
        return
    # Report the problem that stands first in the file; best_match within that place.
    def position(e):
        s = doc.span(base + tuple(e.absolute_path))
        return (s.line, s.column)
    first = min(position(e) for e in errors)
    here = [e for e in errors if position(e) == first]
    # An unknown key explains a missing one better than the reverse ('objcts' vs 'objects').
    unknown = [e for e in here if e.validator == "additionalProperties"]
    from jsonschema.exceptions import best_match   # the error path only: jsonschema is slow to import

    err = best_match(unknown or here)
    raise _to_diagnostic(doc, base, err)


def _describe(v) -> str:
    if v is None:
        return "nothing (null)"
    if isinstance(v, bool):
        return f"the boolean {str(v).lower()}"
    if isinstance(v, (int, float)):
        return f"the number {v}"
    if isinstance(v, str):
        return f"the text '{v}'" if len(v) < 40 else "a text"
    if isinstance(v, list):
        return f"a list of {len(v)}"
    if isinstance(v, dict):
        return "a mapping"
    return type(v).__name__


def _where(path) -> str:
    named = [p for p in path if isinstance(p, str)]
    return f" in {named[-1]}" if named else " at the top level"


def _to_diagnostic(doc: Document, base: tuple, e) -> SchemaError:
    path = base + tuple(e.absolute_path)
    span = doc.span(path)
    v = e.validator
    schema = e.schema if isinstance(e.schema, dict) else {}
    defined = (doc.data.get("define") or {}) if isinstance(doc.data, dict) else {}
    if "patternProperties" in e.relative_schema_path or "patternProperties" in e.schema_path:
        key = path[-1] if path else None
        if isinstance(key, str) and key not in defined:
            # Not a definition: most likely a misspelt key of the object.
            known = list(scene_schema()["$defs"]["node"]["properties"]) + list(defined)
            return SchemaError(f"unknown key or definition '{key}'{did_you_mean(key, known)}",
                               doc.span(path, key=True))
    if v == "additionalProperties" and isinstance(e.instance, dict):
        allowed = list(schema.get("properties", {}))
        extra = [k for k in e.instance if k not in allowed]
        if schema.get("patternProperties"):
            import re
            pats = list(schema["patternProperties"])
            extra = [k for k in extra if not any(re.search(_python_regex(p), k) for p in pats)]
        key = extra[0] if extra else "?"
        return SchemaError(f"unknown key '{key}'{_where(path)}{did_you_mean(key, allowed)}",
                           doc.span(path + (key,), key=True))
    if v == "required":
        missing = e.message.split("'")[1] if "'" in e.message else "?"
        return SchemaError(f"missing key '{missing}'{_where(path)}", span)
    if v == "propertyNames":
        bad = e.instance
        return SchemaError(f"'{bad}' is not a valid name (letters, digits and '_', "
                           "not starting with a digit)", doc.span(path + (bad,), key=True))
    if v == "pattern" and "propertyNames" in e.schema_path:
        return SchemaError(f"'{e.instance}' is not a valid name (letters, digits and '_', "
                           "not starting with a digit)", doc.span(path + (e.instance,), key=True))
    if v == "maxLength" and "propertyNames" in e.schema_path:
        return SchemaError(f"the name '{e.instance[:20]}...' is longer than {e.validator_value} "
                           "characters", doc.span(path + (e.instance,), key=True))
    if v == "pattern" and path and path[-1] == "name":
        return SchemaError("a name is one line of text without control characters", span)
    if v == "maxLength" and path and path[-1] == "name":
        return SchemaError(f"a name has at most {e.validator_value} characters", span)
    if v in ("type", "anyOf", "oneOf"):
        title = schema.get("title")
        if not title and v == "type":
            t = schema["type"]
            title = {"object": "a mapping", "array": "a list", "string": "a text",
                     "number": "a number", "integer": "a whole number",
                     "boolean": "true or false", "null": "nothing"}.get(t, str(t)) \
                if isinstance(t, str) else " or ".join(t)
        elif title:
            title = ("an " if title[0] in "aeiou" else "a ") + title
        else:
            title = "a different value"
        return SchemaError(f"expected {title}{_where(path)}, found {_describe(e.instance)}", span)
    if v == "enum":
        options = schema["enum"]
        return SchemaError(f"'{e.instance}' is not one of {', '.join(map(str, options))}"
                           f"{did_you_mean(e.instance, options)}", span)
    if v in ("minItems", "maxItems"):
        n = len(e.instance)
        lim = schema.get("minItems"), schema.get("maxItems")
        want = str(lim[0]) if lim[0] == lim[1] else \
            (f"at least {lim[0]}" if v == "minItems" else f"at most {lim[1]}")
        plural = "" if want.endswith(" 1") or want == "1" else "s"
        return SchemaError(f"expected {want} item{plural}{_where(path)}, found {n}", span)
    if v in ("minProperties", "maxProperties"):
        keys = ", ".join(schema.get("properties", {})) or "a key"
        if schema.get("minProperties") == schema.get("maxProperties") == 1:
            return SchemaError(f"each step{_where(path)} has exactly one key of: {keys}", span)
        return SchemaError(f"{format_path(path)}: {e.message}", span)
    if v in ("minimum", "maximum"):
        return SchemaError(f"{e.instance} is out of range{_where(path)} "
                           f"({e.validator} {e.validator_value})", span)
    return SchemaError(f"{e.message}{_where(path)}", span)
