"""IR-to-IR passes, chosen by what a backend declares it supports (`SUPPORTS` in its
module): a backend gets a scene it can write entirely.

- `finite`: for mesh backends. What has no finite mesh is decided here, once: a kind
  with `no_mesh` is left out with a warning, except a half-space (a plane) as a direct
  member of an intersection or difference, where it trims the others; an intersection
  of half-spaces only, or a difference that starts with one, is infinite and left out.
- `camera`: a camera type the backend lacks becomes the nearest perspective camera,
  with a warning (glTF has no fisheye).
- `literal_members`: a literal run (siblings written out one by one, expanded over
  arrays: gencompile.expand.runs) becomes its members again, for a backend that does not
  declare `literal_runs`, or whose run is of a kind it lowers to a mesh.
- `defaults`: the scene's `default` texture (#default) is put into the materials
  (gencompile.scene_defaults) for a backend that does not declare `defaults`.
- `meshes`: a kind the backend has no native object for (not in its `kinds`, or named
  in option `lower_to_mesh`) becomes a TriangleMesh made by the kind's mesh builder
  (POV-Ray: mesh2); manifold3d is imported only when a scene has such a node.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import ir, kinds

FISHEYE_MAX_ANGLE = 150.0   # the widest perspective that still looks like the fisheye


def lower(scene: ir.Scene, supports: dict, result, options: dict | None = None) -> ir.Scene:
    """The passes `supports` calls for, in order; warnings go to `result.warn`."""
    options = options or {}
    native = supports.get("kinds")
    forced = set(options.get("lower_to_mesh") or ())
    lacking = {k for k, kind in kinds.KINDS.items() if kind.dimension == 3
               and (k not in native or k in forced)} if native else set()
    if _has_literal_runs(scene):
        keep = supports.get("literal_runs", False)
        scene = literal_members(scene, lambda t: keep and kinds.of(t).name not in lacking)
    if native is not None:           # a backend that writes kinds natively (SDL)
        native_if = {k: f for k, f in (supports.get("native_if") or {}).items()
                     if k not in lacking}
        if lacking or native_if:
            scene = meshes(scene, lacking, options.get("quality"), native_if, options)
    if supports.get("finite_only"):
        scene = finite(scene, result.warn)
    if not supports.get("defaults"):     # no #default of its own: into the materials
        from .scene_defaults import apply_defaults
        scene = apply_defaults(scene)
    cameras = supports.get("cameras")
    if cameras is not None and scene.camera.kind not in cameras:
        scene = replace(scene, camera=perspective_camera(scene.camera, result.warn))
    return scene


def finite(scene: ir.Scene, warn) -> ir.Scene:
    """The scene without what has no finite mesh (the IR is copied, not changed)."""
    f = Finite(warn)
    # A top-level object left out keeps its place, as an empty union with its name, so
    # that object names (object<index>) and --objects still refer to the scene as written.
    objects = [lo if (lo := f.object(o)) is not None else
               ir.CSG(span=o.span, op="union", children=[], name=o.name)
               for o in scene.objects]
    # a plane or quadric definition is no mesh of its own (its uses that trim refer to it)
    definitions = [d for d in map(f.definition, scene.definitions)
                   if d is not None and not _trims(d.body)]
    return replace(scene, objects=objects, definitions=definitions)


class Finite:
    """The `finite` pass, object by object (mesh evaluation runs it on what it selects)."""

    def __init__(self, warn):
        self.warn = warn
        self._defs: dict = {}

    def object(self, n):
        """A top-level object without what has no finite mesh, or None."""
        return self._node(n, False)

    def definition(self, d: ir.Definition):
        if d.name not in self._defs and _trims(d.body):
            self._defs[d.name] = d      # a plane or quadric by name: its uses decide
        if d.name not in self._defs:
            body = self._node(d.body, False)
            self._defs[d.name] = None if body is None else replace(d, body=body)
        return self._defs[d.name]

    def _node(self, n, trims: bool):
        """n lowered, or None; `trims`: n is a direct member of intersection/difference."""
        if isinstance(n, ir.CSG):
            return self._csg(n)
        if isinstance(n, ir.InstanceSet):
            t = self._node(n.template, False)
            return None if t is None else replace(n, template=t)
        if isinstance(n, ir.Use):
            if _trims(n):               # a plane or quadric by name trims the others
                if trims:
                    return n
                self.warn(f"{kinds.of(_body(n)).no_mesh}; it is left out", n.span)
                return None
            d = self.definition(n.definition)
            return None if d is None else replace(n, definition=d)
        kind = kinds.of(n)
        if kind is not None and kind.no_mesh is not None:
            if trims and kind.half_space:
                return n
            self.warn(f"{kind.no_mesh}; it is left out", n.span)
            return None
        return n

    def _csg(self, n: ir.CSG):
        inner = n.op in ("intersection", "difference")
        kept = [self._node(c, inner) for c in n.children]
        children = [c for c in kept if c is not None]
        if not inner:
            return replace(n, children=children) if children else None
        if n.op == "intersection" and all(map(_is_half_space, children)):
            if children:
                self.warn("an intersection of planes only is infinite; it is left out", n.span)
            return None
        if n.op == "difference" and (not kept or kept[0] is None or _is_half_space(kept[0])):
            if kept and kept[0] is not None:
                self.warn("a difference that starts with an infinite plane is infinite; "
                          "it is left out", n.span)
            return None
        return replace(n, children=children)


def _has_literal_runs(scene: ir.Scene) -> bool:
    def walk(n):
        if isinstance(n, ir.InstanceSet):
            return n.literal is not None or walk(n.template)
        return isinstance(n, ir.CSG) and any(map(walk, n.children))
    return any(map(walk, scene.objects)) or any(walk(d.body) for d in scene.definitions)


def literal_members(scene: ir.Scene, keep) -> ir.Scene:
    """The scene with each literal run whose template `keep` refuses made its members,
    each as the member alone would have been expanded (its own span, its values)."""
    defs: dict = {}

    def split(n) -> list:
        if isinstance(n, ir.CSG):
            return [replace(n, children=[c for k in n.children for c in split(k)])]
        if isinstance(n, ir.Use):
            d = n.definition
            if d.name not in defs:
                defs[d.name] = replace(d, body=split(d.body)[0])
            return [replace(n, definition=defs[d.name])]
        if isinstance(n, ir.InstanceSet):
            if n.literal is not None and not keep(n.template):
                return [member(n, i) for i in range(n.count)]
            return [replace(n, template=split(n.template)[0])]
        return [n]

    objects = [c for o in scene.objects for c in split(o)]
    for d in scene.definitions:       # definitions no object uses stay as they are
        if d.name not in defs:
            split(ir.Use(span=d.span, definition=d))
    return replace(scene, objects=objects,
                   definitions=[defs.get(d.name, d) for d in scene.definitions])


def member(n: ir.InstanceSet, i: int):
    """Member i of a literal run, as the node its object alone expands to."""
    from .expand.generators import gather_material
    t = n.template
    kind = kinds.of(t)
    values = {}
    for name, rank in kind.batch_fields:
        v = getattr(t, name)
        if np.ndim(v) > rank:
            values[name] = np.asarray(v[i])
    material = t.material
    if material is not None:
        material = gather_material(material, i)
        if material is t.material:
            material = replace(material)     # each object has its own, as when expanded alone
    run = n.literal
    transforms = [replace(_transform_at(x, i), path=run.member_path(x.path, i))
                  for x in t.transforms]
    return replace(t, span=run.span(i), transforms=transforms,
                   material=material, **values)


def meshes(scene: ir.Scene, lacking: set, quality=None, native_if=None,
           options=None) -> ir.Scene:
    """The scene with every node of a kind in `lacking` made a TriangleMesh, and every
    node of a kind in `native_if` whose predicate(node, options) is false (a twisted
    linear_extrude: POV-Ray's prism cannot twist)."""
    state = {}
    native_if = native_if or {}

    def lacks(n, kind) -> bool:
        if kind.name in lacking:
            return True
        test = native_if.get(kind.name)
        return test is not None and not test(n, options or {})

    def evaluator():
        if "ev" not in state:
            from . import mesh        # manifold3d: only for a scene that needs it
            state["mesh"] = mesh
            state["ev"] = mesh.Evaluator(scene, quality or mesh.Quality())
        return state["ev"]

    def triangles(n, i, template_of=None):
        from .expand.generators import gather_material
        ev = evaluator()
        budget = (options or {}).get("max_triangles")
        if budget is not None:        # refuse a mesh2 too big to build, before building it
            state["mesh"].check_triangle_budget([n], ev.quality, budget)
        v, f = state["mesh"].mesh_arrays(ev.check(ev.primitive(n, i), n, "the mesh"))
        src = template_of or n
        return ir.TriangleMesh(span=n.span, material=gather_material(n.material, i) if n.material else None,
                               transforms=[_transform_at(t, i) for t in n.transforms],
                               hollow=n.hollow, no_shadow=n.no_shadow, name=n.name,
                               photons=n.photons, clipped_by=n.clipped_by, bounded_by=n.bounded_by,
                               vertices=v, triangles=f, source=kinds.of(src).name)

    defs: dict = {}

    def lowered(n) -> list:
        """n lowered: a list, as an instance set of varying meshes becomes its members."""
        if n.clipped_by or n.bounded_by:      # the clip objects are lowered too
            clips = {k: [c for o in getattr(n, k) or () for c in lowered(o)] or None
                     for k in ("clipped_by", "bounded_by")}
            inner = lowered(replace(n, clipped_by=None, bounded_by=None))
            if len(inner) == 1:
                return [replace(inner[0], **clips)]
            return [ir.CSG(span=n.span, op="union", children=inner, **clips)]
        if isinstance(n, ir.CSG):
            return [replace(n, children=[c for k in n.children for c in lowered(k)])]
        if isinstance(n, ir.Use):
            d = n.definition
            if d.name not in defs:
                (body,) = lowered(d.body) if not isinstance(d.body, ir.InstanceSet) else                     [ir.CSG(span=d.body.span, children=lowered(d.body))]
                defs[d.name] = replace(d, body=body)
            return [replace(n, definition=defs[d.name])]
        if isinstance(n, ir.InstanceSet):
            t, kind = n.template, kinds.of(n.template)
            if isinstance(t, ir.CSG) or kind is None or not lacks(t, kind):
                inner = lowered(t) if isinstance(t, ir.CSG) else [t]
                return [replace(n, template=inner[0])]
            if not any(np.ndim(getattr(t, f)) > r for f, r in kind.batch_fields):
                return [replace(n, template=triangles(t, None))]
            members = [triangles(t, k) for k in range(n.count)]
            return [ir.CSG(span=n.span, op="union", children=members, material=n.material,
                           transforms=n.transforms, hollow=n.hollow, no_shadow=n.no_shadow,
                           name=n.name)]
        kind = kinds.of(n)
        if kind is not None and lacks(n, kind):
            return [triangles(n, None)]
        return [n]

    objects = [c for o in scene.objects for c in lowered(o)]
    for d in scene.definitions:       # definitions no object uses stay as they are
        if d.name not in defs and d.dimension == 3:
            lowered(ir.Use(span=d.span, definition=d))
    return replace(scene, objects=objects,
                   definitions=[defs.get(d.name, d) for d in scene.definitions])


def _transform_at(t: ir.Transform, i):
    base = 2 if t.op == "matrix" else 1
    v = np.asarray(t.value)
    return t if i is None or v.ndim == base else ir.Transform(t.op, v[i], t.path)


def _is_half_space(n) -> bool:
    """A plane (maybe through definition uses): infinite on its own. A quadric is not
    counted: whether its intersection is bounded is the mesh evaluation's to say."""
    while isinstance(n, ir.Use):
        n = n.definition.body
    return isinstance(n, ir.Plane)


def _body(n):
    while isinstance(n, ir.Use):
        n = n.definition.body
    return n


def _trims(n) -> bool:
    """A half-space kind (a plane, a quadric), maybe through definition uses."""
    while isinstance(n, ir.Use):
        n = n.definition.body
    kind = kinds.of(n)
    return kind is not None and kind.half_space


def perspective_camera(c: ir.Camera, warn) -> ir.Camera:
    """The nearest perspective camera to `c` (fisheye: its angle, at most 150 degrees)."""
    if c.kind == "fisheye":
        angle = min(c.angle if c.angle is not None else 180.0, FISHEYE_MAX_ANGLE)
        warn(f"glTF has no fisheye camera: written as the nearest perspective camera "
             f"({angle:g} degrees across)", c.span)
        return replace(c, kind="perspective", angle=angle)
    # POV-Ray's defaults: omnimax 180 degrees, panoramic and cylinder 90, spherical 360
    wide = c.angle if c.angle is not None else {"ultra_wide_angle": 180.0, "omnimax": 180.0,
                                                "spherical": 360.0}.get(c.kind)
    if wide is not None and wide > FISHEYE_MAX_ANGLE:
        warn(f"the {c.kind} camera is written as the nearest perspective one "
             f"({FISHEYE_MAX_ANGLE:g} degrees across)", c.span)
        return replace(c, kind="perspective", angle=FISHEYE_MAX_ANGLE)
    warn(f"the {c.kind} camera is written as a perspective one", c.span)
    return replace(c, kind="perspective")
