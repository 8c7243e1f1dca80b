"""Params, definitions, templates, conditionals and generators -> the IR Scene.

A generator (`repeat`) binds its loop variables to whole numpy ranges and expands its
body once, so 20 001 spheres are one InstanceSet with (20001, 3) centres. A scalar
object is a batch of one: every construct is expanded by one function for both
(`Objects.parts`). Bodies that cannot be evaluated over arrays (a recursive template, a
conditional that differs per instance inside CSG, ...) are expanded once per value
instead; both paths give the same scene (tests/test_expansion_paths.py).

Modules by job: values (numbers, vectors, colours, transforms), scene (params, camera,
lights, settings, environment), appearance (materials), objects (kinds, CSG, `if`,
modifiers), templates (definitions and calls), generators (`repeat` and batches),
library (imports, user functions, `let`, the animation clock).
"""
from __future__ import annotations

from ..expr import CONSTANTS
from ..limits import Limits
from ..loader import Document
from ..transform_bounds import check_scene_transforms
from .appearance import Appearance
from .patterns import Patterns
from .generators import Generators
from .looks import Looks
from .library import Library
from .objects import Objects
from .runs import Runs
from .scene import SceneParts
from .templates import Templates
from .values import Values


class Expander(Values, SceneParts, Looks, Appearance, Patterns, Objects, Templates, Generators,
               Runs, Library):
    """Turns a validated Document into an ir.Scene."""

    def __init__(self, doc: Document, overrides: dict | None = None, limits: Limits = Limits(),
                 vectorise: bool = True):
        self.doc = doc
        self.data = doc.data
        self.overrides = dict(overrides or {})
        self.limits = limits
        self.vectorise = vectorise
        self.instances = 0
        self.calls = 0
        self.csg_depth = 0      # CSG nodes open around the one being expanded
        self.global_names: dict = dict(CONSTANTS)
        self.load_library()     # defs_src, mats_src, param_src, functions: imports merged
        self.definitions: dict = {}     # name -> ir.Definition, in first-use order
        self._def_sizes: dict = {}      # name -> (objects it stands for, CSG nesting)
        self._mat_cache: dict = {}
        self._mat_stack: list = []
        self._seen: dict = {}


def expand(doc: Document, overrides: dict | None = None, limits: Limits = Limits(),
           vectorise: bool = True):
    """Expand a validated Document into an ir.Scene (params overridden by `overrides`).

    vectorise=False expands every generator member by member (the fallback path).
    """
    expander = Expander(doc, overrides, limits, vectorise)
    scene = expander.scene()
    if getattr(expander, "tessellated", False):    # per-object segments, fa, fs
        from ..tessellation import resolved
        scene = resolved(scene)
    check_scene_transforms(scene, expander.span)
    return scene
