"""The kind registry: every object kind declared once.

A kind module declares a `Kind` with its `Field`s. From that one declaration come the
IR node class (`kind.node`), the batch rank of each field (how many axes one value has;
an instance set adds one in front), the kind's JSON Schema fragment (`kind.schema()`,
assembled into schemas/scene.schema.json by gencompile.schema_build) and the conversion
and checks expansion applies (gencompile.expand.objects). Backends keep one handler per
kind: `PovGenerator.node_<kind>` (or a lowering to mesh2) and a builder in
`gencompile.mesh.builders` (or a declared `no_mesh` policy).

To add a kind: declare it in a module here (fields, defaults, bounds, checks), add it to
`MODULES`, write its SDL handler and its mesh builder (or `no_mesh`), an example and its
tests. tests/test_kinds.py fails until every part is there.
"""
from __future__ import annotations

import importlib
from dataclasses import field as dc_field, make_dataclass
from typing import Callable

import numpy as np

from ..lazy_classes import record, shared_repr
from ..nodes import Node


class _Required:
    def __repr__(self):
        return "<required>"


REQUIRED = _Required()

# field type -> (batch rank of one value or None if it cannot vary per instance,
#                JSON Schema fragment)
FIELD_TYPES = {
    "number": (0, {"$ref": "#/$defs/number"}),
    "vector2": (1, {"$ref": "#/$defs/vector2"}),
    "vector3": (1, {"$ref": "#/$defs/vector"}),
    # a 4D vector [x, y, z, w] (a julia_fractal's parameter and slice)
    "vector4": (1, {"type": "array", "items": {"$ref": "#/$defs/number"},
                    "minItems": 4, "maxItems": 4}),
    # a list of points, or an expression giving one (a list comprehension)
    "points2": (2, {"anyOf": [{"type": "array", "items": {"$ref": "#/$defs/vector2"},
                               "minItems": 1}, {"type": "string", "minLength": 1}]}),
    "points3": (2, {"anyOf": [{"type": "array", "items": {"$ref": "#/$defs/vector"},
                               "minItems": 1}, {"type": "string", "minLength": 1}]}),
    "bool": (None, {"type": "boolean"}),
    # a literal string, or {expr: EXPRESSION} giving one
    "string": (None, {"anyOf": [{"type": "string"}, {
        "type": "object", "properties": {"expr": {"type": "string", "minLength": 1}},
        "required": ["expr"], "additionalProperties": False}]}),
    "file": (None, {"type": "string", "minLength": 1}),
    # a polyhedron's faces: lists of point indices
    "faces": (None, {"type": "array", "minItems": 1, "items": {
        "type": "array", "minItems": 3, "items": {"type": "integer", "minimum": 0}}}),
    "child": (None, {"$ref": "#/$defs/node"}),
    # one 2D object (a shape, 2D CSG, offset, projection): a sweep's profile
    "profile": (None, {"$ref": "#/$defs/node"}),
    # OpenSCAD's polygon paths: lists of indices into `points`
    "paths": (None, {"anyOf": [{"type": "array", "minItems": 1, "items": {
        "type": "array", "minItems": 3, "items": {"type": "integer", "minimum": 0}}},
        {"type": "string", "minLength": 1}]}),
    "children": (None, {"$ref": "#/$defs/node_list"}),
    # an expression string of the field's `variables` (x, y, z), parsed once in expansion
    "function": (None, {"type": "string", "minLength": 1}),
    # a list of one-key mappings {tag: {sub-fields}}, the tags and sub-fields in `variants`
    "variants": (None, None),
}


@record(frozen=True)
class Field:
    """One argument of a kind.

    `positive`: the value must be > 0; the text names it in the error ("the radius must
    be positive"). `per_instance`: whether a generator may give each instance its own
    value (only for types with a batch rank). `library`: for a file, folders where a bare
    file name not found in the scene's folder is looked for (POV-Ray's fonts).
    """

    name: str
    type: str
    default: object = REQUIRED
    positive: str | None = None
    per_instance: bool = True
    description: str = ""
    variables: tuple = ("x", "y", "z")     # "function": the names it is a function of
    variants: tuple = ()                   # "variants": ((tag, (Field, ...)), ...)
    choices: tuple = ()       # a string field's allowed values (the schema's enum)
    library: tuple = ()       # "file": folders a bare name not in the scene's folder is looked for in

    def __post_init__(self):
        if self.type not in FIELD_TYPES:
            raise ValueError(f"unknown field type {self.type!r}")

    @property
    def rank(self) -> int | None:
        """Axes of one value (0 number, 1 vector, 2 point list); None: never batched."""
        rank = FIELD_TYPES[self.type][0]
        return rank if self.per_instance else None

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def schema(self) -> dict:
        """This field's JSON Schema fragment."""
        if self.choices:
            return {"enum": list(self.choices)}
        if self.type != "variants":
            return dict(FIELD_TYPES[self.type][1])
        items = []
        for tag, fields in self.variants:
            inner = {"type": "object",
                     "properties": {f.name: f.schema() for f in fields},
                     "additionalProperties": False}
            req = [f.name for f in fields if f.required]
            if req:
                inner["required"] = req
            items.append({"type": "object", "properties": {tag: inner}, "required": [tag],
                          "additionalProperties": False})
        return {"type": "array", "items": {"oneOf": items}, "minItems": 1}


@record(eq=False)
class Kind:
    """An object kind: its fields, checks, IR class and backend policies.

    `check(values, fail)` runs after conversion (values: field name -> converted value;
    fail(message, field=None) raises at the field, or at the kind's mapping). `no_mesh`
    is the reason a kind has no finite mesh (mesh backends leave it out with a warning),
    or None when `gencompile.mesh.builders` has a builder for it; `half_space`: as a
    direct member of an intersection or difference it trims the others (a plane, or a
    quadric: built inside the bounds of the others). `family` names an IR
    class shared by several kinds (the CSG operations share `CSG`, told apart by `op`).
    `dimension` 2 marks a 2D kind (a flat region in the x-y plane): valid only as a sweep's
    `profile` (a field of type "profile") or inside 2D CSG and offset there; expansion
    refuses it anywhere else, and a 3D kind inside a profile. CSG kinds take the dimension
    of where they stand.
    """

    name: str
    fields: tuple
    doc: str
    check: Callable | None = None
    no_mesh: str | None = None
    half_space: bool = False
    family: str | None = None
    dimension: int = 3

    @property
    def class_name(self) -> str:
        """The name of its IR class (in gencompile.ir)."""
        return self.family or self.name.capitalize()

    @property
    def node(self) -> type:
        """Its IR class, made at the first use (a dataclass costs start-up time)."""
        return node_class(self.class_name)

    @property
    def list_form(self) -> bool:
        """The kind's value is its children list itself (`union: [...]`)."""
        return len(self.fields) == 1 and self.fields[0].type == "children"

    @property
    def batch_fields(self) -> tuple:
        """(field name, rank) of the fields that may vary per instance."""
        return tuple((f.name, f.rank) for f in self.fields if f.rank is not None)

    def schema(self) -> dict:
        """This kind's JSON Schema fragment (the value under its key)."""
        if self.list_form:
            return dict(FIELD_TYPES["children"][1])
        props = {f.name: f.schema() for f in self.fields}
        out = {"type": "object", "properties": props}
        req = [f.name for f in self.fields if f.required]
        if req:
            out["required"] = req
        out["additionalProperties"] = False
        return out

    def instance(self, node, i: int | None) -> dict:
        """The values of instance `i` of a (possibly batched) node of this kind."""
        out = {}
        for f in self.fields:
            v = getattr(node, f.name)
            if f.rank is not None:
                v = np.asarray(v, dtype=float)
                if i is not None and v.ndim > f.rank:
                    v = v[i]
            out[f.name] = v
        return out


def _node_class(kind: Kind, class_name: str, extra=()) -> type:
    fields = list(extra)
    for f in kind.fields:
        if f.type in ("children", "variants"):
            fields.append((f.name, list, dc_field(default_factory=list)))
        elif f.type == "bool":
            fields.append((f.name, bool, dc_field(default=bool(f.default)
                                                  if not f.required else False)))
        else:
            fields.append((f.name, object, dc_field(default=None)))
    cls = make_dataclass(class_name, fields, bases=(Node,), eq=False, repr=False,
                         namespace={"__doc__": kind.doc, "__module__": "gencompile.ir"})
    cls.__repr__ = shared_repr      # a dataclass's, not compiled for each class
    return cls


MODULES = ("shapes", "csg", "ops", "implicit", "profiles", "sweeps", "data", "quadrics",
           "meshes", "fractals", "surfaces")

KINDS: dict = {}           # name -> Kind, in declaration order
CLASS_KINDS: dict = {}     # IR class name -> the first kind declared with it
CLASSES: dict = {}         # IR class name -> class, for the classes made so far


def register(kind: Kind) -> Kind:
    """Add a kind to the registry (its IR class is made at its first use)."""
    if kind.name in KINDS:
        raise ValueError(f"kind {kind.name!r} declared twice")
    CLASS_KINDS.setdefault(kind.class_name, kind)
    KINDS[kind.name] = kind
    return kind


def node_class(class_name: str) -> type:
    """The IR class called `class_name`, made from the first kind declared with it (a
    family's kinds share one, told apart by its `op` field)."""
    cls = CLASSES.get(class_name)
    if cls is None:
        kind = CLASS_KINDS[class_name]
        extra = [("op", str, dc_field(default=kind.name))] if kind.family else []
        cls = CLASSES[class_name] = _node_class(kind, class_name, extra)
        if not kind.family:
            cls.KIND = kind
    return cls


def get(name: str) -> Kind:
    """The Kind called `name` (KeyError if there is none)."""
    return KINDS[name]


def of(node) -> Kind | None:
    """The Kind of an IR node (None for Use, InstanceSet)."""
    if getattr(type(node), "KIND", None) is not None:
        return type(node).KIND
    op = getattr(node, "op", None)
    return KINDS.get(op) if op is not None else None


for _m in MODULES:
    importlib.import_module(f"{__name__}.{_m}")
