"""The kind registry: every kind complete in every backend, the schema generated from it."""
import glob
import os

import numpy as np
import pytest
import yaml

import gencompile
from gencompile import kinds, schema_build
from gencompile.mesh import builders as mesh_builders
from gencompile.backends.pov import PovGenerator
from gencompile.expand import Expander
from gencompile.expand.values import Env
from gencompile.expr import CONSTANTS

from conftest import ROOT

KINDS = list(kinds.KINDS.values())


def _kind_keys(node, out):
    if isinstance(node, dict):
        out.update(node)
        for v in node.values():
            _kind_keys(v, out)
    elif isinstance(node, list):
        for v in node:
            _kind_keys(v, out)
    return out


EXAMPLE_KEYS = set()
for _path in glob.glob(os.path.join(ROOT, "examples", "**", "*.yaml"), recursive=True):
    with open(_path, encoding="utf-8") as _f:
        _doc = yaml.safe_load(_f)
    _kind_keys(_doc.get("objects", []), EXAMPLE_KEYS)
    _kind_keys(_doc.get("define", {}), EXAMPLE_KEYS)


def test_checked_in_schema_is_the_generated_one():
    with open(os.path.join(ROOT, "schemas", "scene.schema.json"), encoding="utf-8") as f:
        assert f.read() == schema_build.schema_text(), \
            "regenerate: .venv/bin/python -m gencompile.schema_build --write"


@pytest.mark.parametrize("kind", KINDS, ids=lambda k: k.name)
def test_kind_is_complete(kind):
    assert kind.name in EXAMPLE_KEYS, f"no example in examples/ uses '{kind.name}'"
    handler = "node_" + kind.node.__name__.lower()
    assert hasattr(PovGenerator, handler) or kind.name in mesh_builders.all_builders(), \
        f"PovGenerator has no {handler}, and no mesh builder lowers '{kind.name}' to mesh2"
    if not kind.family:
        assert (kind.name in mesh_builders.all_builders()) != (kind.no_mesh is not None), \
            f"'{kind.name}' needs a mesh builder or a declared no_mesh policy, not both"
    assert kind.doc
    assert kind.node.__module__ == "gencompile.ir" and getattr(gencompile.ir, kind.node.__name__) \
        is kind.node


def test_schema_fragment_comes_from_the_fields():
    s = kinds.get("cylinder").schema()
    assert list(s["properties"]) == ["base", "cap", "radius", "open"]
    assert s["required"] == ["base", "cap", "radius"] and s["properties"]["open"] == {"type": "boolean"}
    assert kinds.get("union").schema() == {"$ref": "#/$defs/node_list"}
    assert dict(kinds.get("cone").batch_fields) == {"base": 1, "base_radius": 0, "cap": 1,
                                                    "cap_radius": 0}


def _expander(text="objects: []\n"):
    return Expander(gencompile.load_string(text, "t.yaml"))


@pytest.mark.parametrize("ftype, value, expected", [
    ("number", "1 + 2", 3.0),
    ("vector3", "[1, 2, 3]*2", [2, 4, 6]),
    ("vector3", 2, [2, 2, 2]),
    ("vector2", [1, "pi"], [1, np.pi]),
    ("points2", [[0, 0], [1, 0], [0, "2*1"]], [[0, 0], [1, 0], [0, 2]]),
    ("points3", [[0, 0, 0], "x + y"], [[0, 0, 0], [1, 1, 0]]),
    ("bool", True, True),
    ("string", "hello", "hello"),
])
def test_field_types_convert(ftype, value, expected):
    ex = _expander()
    got = ex.field(kinds.Field("f", ftype), value, ("objects",), Env(dict(CONSTANTS)))
    assert np.allclose(got, expected) if ftype not in ("bool", "string") else got == expected


def test_field_types_convert_per_instance():
    ex = _expander()
    env = Env(dict(CONSTANTS, t=gencompile.expr.Value(False, np.arange(4.0))), n=4)
    pts = ex.field(kinds.Field("p", "points2"), [[0, "t"], ["t", 1]], ("objects",), env)
    assert pts.shape == (4, 2, 2) and pts[3].tolist() == [[0, 3], [3, 1]]
    assert kinds.Field("p", "points2").rank == 2


def test_a_2d_vector_field_refuses_a_3d_value():
    ex = _expander()
    with pytest.raises(gencompile.GenCompileError, match="2D vector"):
        ex.field(kinds.Field("f", "vector2"), "x + y", ("objects",), Env(dict(CONSTANTS)))


def test_child_fields_expand_to_nodes():
    ex = _expander()
    env = Env(dict(CONSTANTS))
    one = ex.field(kinds.Field("c", "child"), {"sphere": {"radius": 1}}, ("objects",), env)
    assert type(one).__name__ == "Sphere"
    many = ex.field(kinds.Field("c", "children"), [{"sphere": {"radius": 1}},
                                                    {"box": {"corner1": 0, "corner2": 1}}],
                    ("objects",), env)
    assert [type(n).__name__ for n in many] == ["Sphere", "Box"]
