"""Property-based tests and bounded fuzzing (hypothesis); bench/fuzz.py runs them longer.

- the expression parser and the loader only ever raise the user-error family;
- random valid scenes (every documented construct: patterns, normals, finishes, lights,
  camera types, fog, settings, definitions, templates) compile to every target without
  an internal error, twice to the same bytes; a sample of their SDL is rendered by the
  real POV-Ray; STL outputs are closed, manifold solids.
"""
import os
import shutil

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings

import gencompile
from gencompile.diagnostics import BackendError, GenCompileError
from gencompile.expr import CONSTANTS, Value, evaluate
from gencompile.loader import load_bytes
from gencompile.povray import render_sdl

import strategies as S

FAST = settings(max_examples=200, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=12, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

NAMES = dict(CONSTANTS, t=Value(False, np.linspace(-1, 1, 7)), s=Value(False, np.asarray(2.0)))


def check_expression(text):
    try:
        evaluate(text, NAMES)
    except GenCompileError:
        pass


def check_loader(raw):
    try:
        doc = load_bytes(raw, "fuzz.yaml")
        gencompile.compile(doc, "pov")
    except GenCompileError:
        pass


@FAST
@given(S.expressions)
def test_expression_parser_never_crashes(text):
    check_expression(text)


@FAST
@given(S.yaml_bytes)
def test_loader_never_crashes(raw):
    check_loader(raw)


def compile_all(text):
    doc = gencompile.load_string(text, "random.yaml")
    out = {}
    for target in ("pov", "glb", "obj", "stl", "3mf"):
        try:
            out[target] = gencompile.compile(doc, target, options={})
        except BackendError as e:      # e.g. an intersection of disjoint parts is empty
            assert "no finite solid" in e.message, e.message
    return out


_rendered = []


@SLOW
@given(S.scenes)
def test_random_scenes_compile_to_every_target(scene):
    text = S.scene_text(scene)
    first = compile_all(text)
    assert compile_all(text) == first          # deterministic bytes
    if "stl" in first:
        mesh = trimesh.load(trimesh.util.wrap_as_stream(first["stl"]), file_type="stl")
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    if shutil.which("povray") and len(_rendered) < 4:
        _rendered.append(text)
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            render_sdl(first["pov"], os.path.join(tmp, "x.png"), 16, 12, "draft")


def test_regressions_found_by_fuzzing():
    # A chain of 2000 additions once overflowed the evaluator's recursion.
    with pytest.raises(GenCompileError, match="nested deeper"):
        evaluate("+".join(["1"] * 2000), NAMES)


def test_random_scenes_draw_from_every_documented_pattern_normal_and_finish():
    import json

    from gencompile import materials as lib
    from gencompile.schema import schema_text
    text = schema_text()
    start = text.index('"pattern": {')
    from gencompile import patterns as reg
    every = json.loads(text[text.index("[", start):text.index("]", start) + 1])
    assert S.PATTERNS == [p for p in every if p not in reg.REQUIRED and p != "average"]
    assert S.NORMALS == list(lib.NORMAL_PATTERNS)
    assert S.FINISH_BASES == list(lib.METAL_FINISHES)
