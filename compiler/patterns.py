"""The pattern registry: every POV-Ray pattern the language has, declared once.

One `Pattern` per pattern says its arguments (positional ones written right after the
keyword in SDL, keyword ones as `name value`), whether it takes a fixed list of entries
(checker's two colours) instead of a map, and where it may be used. From the table come
the schema of pigments, normals and textures (`schema_defs`), the checks in expansion
(`compiler/expand/patterns.py`) and the SDL (`backends/pov_patterns.py`). Adding a pattern
is adding one line here.
"""
from __future__ import annotations

from .lazy_classes import record


@record(frozen=True)
class Arg:
    """One argument: `type` is number, int, vector, vector2 or bool; `positional` ones
    follow the keyword in SDL (`gradient <1, 0, 0>`), the others are `sdl_name value`."""

    name: str
    type: str = "number"
    positional: bool = False
    sdl_name: str | None = None
    doc: str = ""


@record(frozen=True)
class Pattern:
    """One pattern: its arguments, its map's form and where it may be used."""

    name: str
    args: tuple = ()
    entries: int | None = None       # a list pattern: exactly this many map entries
    sdl: str | None = None           # the SDL keyword, when it is not the name
    uses: tuple = ("pigment", "normal", "texture")
    doc: str = ""

    @property
    def keyword(self) -> str:
        return self.sdl or self.name


_PLAIN = ("agate bozo granite leopard marble wood spotted onion wrinkles ripples waves dents "
          "bumps boxed cylindrical spherical planar radial cells").split()

PATTERNS = {p.name: p for p in [
    Pattern("agate", (Arg("agate_turb", doc="the agate's own turbulence (default 1)"),)),
    *(Pattern(n) for n in _PLAIN if n != "agate"),
    Pattern("gradient", (Arg("direction", "vector", positional=True,
                             doc="the direction the pattern ramps along"),)),
    Pattern("gradient_x", sdl="gradient x"),
    Pattern("gradient_y", sdl="gradient y"),
    Pattern("gradient_z", sdl="gradient z"),
    Pattern("checker", entries=2),
    Pattern("hexagon", entries=3),
    Pattern("square", entries=4),
    Pattern("triangular", entries=6),
    Pattern("brick", (Arg("brick_size", "vector"), Arg("mortar")), entries=2),
    Pattern("crackle", (Arg("form", "vector"), Arg("metric"), Arg("offset"),
                        Arg("solid", "bool"))),
    Pattern("mandel", (Arg("iterations", "int", positional=True), Arg("exponent", "int"))),
    Pattern("julia", (Arg("complex", "vector2", positional=True),
                      Arg("iterations", "int", positional=True), Arg("exponent", "int"))),
    Pattern("quilted", (Arg("control0"), Arg("control1"))),
    Pattern("spiral1", (Arg("arms", "int", positional=True),)),
    Pattern("spiral2", (Arg("arms", "int", positional=True),)),
    Pattern("facets", (Arg("coords"), Arg("size")), uses=("normal",)),
    Pattern("average", uses=("pigment", "normal", "texture"),
            doc="the weighted mean of its map's entries (the positions are the weights)"),
]}

# Which arguments a pattern must have (POV-Ray refuses the pattern without them).
REQUIRED = {"gradient": ("direction",), "mandel": ("iterations",),
            "julia": ("complex", "iterations"), "spiral1": ("arms",), "spiral2": ("arms",)}

WAVEFORMS = ("ramp_wave", "triangle_wave", "sine_wave", "scallop_wave", "cubic_wave",
             "poly_wave")

# Modifiers every pattern takes, in the order SDL writes them.
MODIFIERS = (
    Arg("turbulence", "turbulence", doc="a number or a vector"),
    Arg("octaves", "int"), Arg("omega"), Arg("lambda"),
    Arg("frequency"), Arg("phase"),
    Arg("waveform", "waveform", doc="ramp_wave (default), triangle_wave, sine_wave, "
        "scallop_wave, cubic_wave or poly_wave"),
    Arg("poly_exponent", doc="poly_wave's exponent"),
    Arg("noise_generator", "int"),
)
MODIFIER_NAMES = tuple(a.name for a in MODIFIERS)

# Warps: the key names the warp; its value is the warp's main argument (or a mapping of its
# arguments, the main one under the warp's own name).
WARPS = {
    "turbulence": (Arg("turbulence", "turbulence"), Arg("octaves", "int"), Arg("omega"),
                   Arg("lambda")),
    "repeat": (Arg("repeat", "vector"), Arg("offset", "vector"), Arg("flip", "vector")),
    "black_hole": (Arg("black_hole", "vector"), Arg("radius", positional=True), Arg("strength"),
                   Arg("falloff"), Arg("inverse", "bool"), Arg("repeat", "vector"),
                   Arg("turbulence", "vector")),
    # the mapping warps: the pattern's x-y plane wrapped onto a plane, a cylinder, a
    # sphere or a torus (`cylindrical: true`), and the cube's six faces (`cubic: true`)
    "planar": (Arg("planar", "vector", doc="the plane's normal"),
               Arg("distance", positional=True)),
    "cylindrical": (Arg("cylindrical", "bool"), Arg("orientation", "vector"),
                    Arg("dist_exp")),
    "spherical": (Arg("spherical", "bool"), Arg("orientation", "vector"), Arg("dist_exp")),
    "toroidal": (Arg("toroidal", "bool"), Arg("orientation", "vector"), Arg("dist_exp"),
                 Arg("major_radius")),
    "cubic": (Arg("cubic", "bool"),),
}

# image_map projections and their SDL map_type numbers
IMAGE_MAP_TYPES = {"planar": 0, "spherical": 1, "cylindrical": 2, "torus": 5}

TRANSFORM_KEYS = ("translate", "rotate", "scale", "matrix", "transform")


def names_for(use: str) -> list:
    """The patterns a pigment, normal or texture may use, in the table's order."""
    return [n for n, p in PATTERNS.items() if use in p.uses]


def all_args() -> dict:
    """Every pattern argument name -> its Arg (the same name means the same type)."""
    out = {}
    for p in PATTERNS.values():
        for a in p.args:
            out.setdefault(a.name, a)
    return out


# ------------------------------------------------------------------ schema

def _arg_schema(a: Arg) -> dict:
    ref = {"number": "number", "int": "number", "vector": "vector", "vector2": "vector2",
           "turbulence": "vector"}
    if a.type == "bool":
        return {"type": "boolean"}
    if a.type == "waveform":
        return {"enum": list(WAVEFORMS)}
    out = {"$ref": f"#/$defs/{ref[a.type]}"}
    if a.doc:
        out = {"description": a.doc, **out}
    return out


def _pattern_props(use: str) -> dict:
    props = {"pattern": {"enum": names_for(use)}}
    for name, a in all_args().items():
        props[name] = _arg_schema(a)
    for a in MODIFIERS:
        props[a.name] = _arg_schema(a)
    props["warp"] = {"type": "array", "items": {"$ref": "#/$defs/warp"}, "minItems": 1}
    props.update({"translate": {"$ref": "#/$defs/vector"},
                  "rotate": {"$ref": "#/$defs/vector"},
                  "scale": {"$ref": "#/$defs/vector"},
                  "matrix": {"$ref": "#/$defs/matrix"},
                  "transform": {"type": "array", "items": {"$ref": "#/$defs/transform_step"}}})
    return props


def _map(entry_ref: str) -> dict:
    return {"type": "array", "minItems": 1,
            "items": {"type": "array", "minItems": 2, "maxItems": 2,
                      "prefixItems": [{"$ref": "#/$defs/number"}, {"$ref": entry_ref}]}}


def _warp_schema() -> dict:
    alts = []
    for name, args in WARPS.items():
        props = {a.name: _arg_schema(a) for a in args}
        alts.append({"type": "object", "required": [name], "minProperties": 1,
                     "properties": props, "additionalProperties": False})
    return {"title": "warp (turbulence, repeat, black_hole, planar, cylindrical, spherical, "
                     "toroidal or cubic, with its arguments)",
            "oneOf": alts}


def schema_defs() -> dict:
    """The schema of `pigment`, `normal`, `material` and `warp`, from the table."""
    pig = _pattern_props("pigment")
    pig["color"] = {"$ref": "#/$defs/color"}
    pig["color_map"] = {"anyOf": [_map("#/$defs/color"), {
        "type": "string", "description": "a colour map of POV-Ray's include files, e.g. M_Wood1A"}]}
    pig["base"] = {"type": "string", "description": "a pigment of POV-Ray's include files to "
                   "start from (e.g. P_WoodGrain8A): what is given here is added to it, "
                   "transforms after its own"}
    pig["pigment_map"] = _map("#/$defs/pigment")
    pig["image_map"] = {"$ref": "#/$defs/image_map"}
    normal = _pattern_props("normal")
    normal["amount"] = {"$ref": "#/$defs/number",
                        "description": "the bump size (POV-Ray's bump_size)"}
    normal["normal_map"] = _map("#/$defs/normal")
    for n in names_for("normal"):     # the short form {bumps: 0.5}
        normal.setdefault(n, {"$ref": "#/$defs/number"})
    mat = _pattern_props("texture")
    mat["base"] = {"type": "string",
                   "description": "a library or scene material to start from, e.g. Chrome_Metal"}
    mat["pigment"] = {"$ref": "#/$defs/pigment"}
    mat["finish"] = {"$ref": "#/$defs/finish"}
    mat["normal"] = {"$ref": "#/$defs/normal"}
    mat["texture_map"] = _map("#/$defs/material")
    mat["layers"] = {"type": "array", "minItems": 1, "items": {"$ref": "#/$defs/material"},
                     "description": "layered textures, the first at the bottom"}
    return {
        "pigment": {"title": "pigment (a colour, or a pattern mapping)",
                    "anyOf": [{"$ref": "#/$defs/color"},
                              {"type": "object", "properties": pig,
                               "additionalProperties": False}]},
        "normal": {"title": "normal (a pattern with an amount, e.g. {bumps: 0.5, scale: "
                            "0.1}, or {pattern: ..., amount: ..., normal_map: ...})",
                   "type": "object", "properties": normal, "additionalProperties": False,
                   "minProperties": 1},
        "material": {"title": "material (a library or scene material name, a colour, or a "
                              "mapping)",
                     "anyOf": [{"type": "string"},
                               {"type": "array", "items": {"$ref": "#/$defs/number"},
                                "minItems": 3, "maxItems": 5},
                               {"type": "object", "properties": mat,
                                "additionalProperties": False}]},
        "warp": _warp_schema(),
        "image_map": {"title": "image_map (a PNG file in the scene's folder tree)",
                      "type": "object",
                      "properties": {"file": {"type": "string"},
                                     "map_type": {"enum": list(IMAGE_MAP_TYPES)},
                                     "interpolate": {"enum": [2, 4]},
                                     "once": {"type": "boolean"}},
                      "required": ["file"], "additionalProperties": False},
    }
