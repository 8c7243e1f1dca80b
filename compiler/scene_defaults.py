"""The `defaults` lowering pass: the scene's `default` texture (POV-Ray's `#default`)
applied to the materials themselves, for backends that have no #default of their own
(the mesh backends).

The language's rule (README, "POV-Ray's library, as data"): the default's parts
(pigment, finish, normal) fill the parts a material leaves open, and an object with no
material gets the default texture; a finish that is given is the whole finish (POV-Ray's
defaults for what it leaves open, as for a texture declared before the #default), and
library textures keep POV-Ray's own defaults (their files are read before it).
"""
from __future__ import annotations

import dataclasses
from dataclasses import replace

from . import ir
from .nodes import Node


def has_defaults(scene: ir.Scene) -> bool:
    """A default pigment or normal: the default finish needs no pass, since mesh
    backends take it as the base of every material without a finish (gencompile.pbr)."""
    return scene.default_pigment is not None or scene.default_normal is not None


def apply_defaults(scene: ir.Scene) -> ir.Scene:
    """The scene with the default texture in its materials (the IR is copied)."""
    if not has_defaults(scene):
        return scene
    default = ir.Material(pigment=scene.default_pigment, normal=scene.default_normal)
    done: dict = {}

    def node(n, top: bool):
        changes = {}
        if n.material is not None:
            changes["material"] = material(n.material, default)
        elif top:
            changes["material"] = replace(default)
        for f in dataclasses.fields(n):
            v = getattr(n, f.name)
            if f.name == "material" or v is None:
                continue
            if isinstance(v, Node):
                changes[f.name] = node(v, False)
            elif isinstance(v, list) and v and all(isinstance(c, Node) for c in v):
                changes[f.name] = [node(c, False) for c in v]
            elif isinstance(v, ir.Definition):
                changes[f.name] = definition(v)
        return replace(n, **changes)

    def definition(d: ir.Definition) -> ir.Definition:
        if d.name not in done:
            done[d.name] = replace(d, body=node(d.body, False))
        return done[d.name]

    objects = [node(o, True) for o in scene.objects]
    definitions = [definition(d) for d in scene.definitions]
    return replace(scene, objects=objects, definitions=definitions)


def material(m: ir.Material, default: ir.Material) -> ir.Material:
    """One material with the default texture's parts where it leaves them open."""
    if m.library is not None:
        return m
    if m.layers or m.texture_map:
        return replace(m, layers=[material(x, default) for x in m.layers],
                       texture_map=[(p, material(x, default)) for p, x in m.texture_map])
    return replace(m, pigment=m.pigment if m.pigment is not None else default.pigment,
                   normal=m.normal if m.normal is not None else default.normal)

