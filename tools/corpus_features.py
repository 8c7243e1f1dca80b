"""The feature catalogue that tools/corpus_sample.py scans scenes for, and the corrections
made by reading the sampled scenes.

A feature's `issue` is None when gencompile's language has it today (README's tour and
schemas/scene.schema.json), else where it is asked for: "11.N" / "12.N" (item N of issue 11,
geometry, or 12, appearance, camera and language), "11" / "12" (in that issue's scope but in
none of its items), or
"none" (asked for by no issue).
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass


@dataclass(frozen=True)
class Feature:
    name: str
    issue: str | None             # None, "11.N", "12.N", "11", "12" or "none"
    pattern: str                  # a regular expression
    inside: str | None = None     # only within `inside { ... }` blocks
    unless: str | None = None     # text matching this is removed first

    def found(self, text: str, blocks) -> bool:
        if self.unless is not None:
            text = re.sub(self.unless, " ", text)
        bodies = [text] if self.inside is None else blocks(text, self.inside)
        return any(re.search(self.pattern, b) for b in bodies)


def _registry_patterns() -> set:
    """The patterns of gencompile's registry (compiler/patterns.py)."""
    try:
        from gencompile import patterns
    except ImportError:          # run with the project's .venv/bin/python
        raise SystemExit("corpus_sample: run it with the project's .venv/bin/python")
    return set(patterns.PATTERNS)


def words(*names) -> str:
    return r"\b(?:%s)\b" % "|".join(names)


def shape(*names) -> str:
    return r"\b(?:%s)\s*\{" % "|".join(names)


GENCOMPILE_PATTERNS = ("bozo", "granite", "agate", "marble", "wood", "spotted", "leopard",
                       "onion", "checker", "wrinkles", "ripples", "waves", "dents", "bumps")
OTHER_PATTERNS = ("mandel", "julia", "quilted", "hexagon", "brick", "radial", "spiral1",
                  "spiral2", "crackle", "cells", "planar", "spherical", "cylindrical",
                  "boxed", "facets", "slope", "aoi", "average", "tiling", "pavement",
                  "pigment_pattern", "image_pattern", "density_file", "square", "triangular",
                  "cubic", "magnet", "object", "function")
PATTERN_BLOCKS = ("pigment", "texture", "normal", "density")
NESTED = r"[^{}]*(?:\{[^{}]*(?:\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}[^{}]*)*\}[^{}]*)*"   # 3 levels
ASPECT = r"\bright\s+-?(?:x\s*\*\s*)?\(?\s*image_width\s*/\s*image_height\s*\)?(?:\s*\*\s*x)?"

POVRAY_FEATURES = [
    # --- geometry (issue 11)
    Feature("shape: blob", None, shape("blob")),
    Feature("shape: bicubic_patch", "11", shape("bicubic_patch")),
    Feature("shape: disc", "11.4", shape("disc")),
    Feature("shape: height_field (png)", None, r"\bheight_field\s*\{\s*png\b"),
    Feature("shape: height_field of other images or a function", "11.3",
            r"\bheight_field\s*\{\s*(?!png\b)"),
    Feature("shape: isosurface", None, shape("isosurface")),
    Feature("shape: julia_fractal", None, shape("julia_fractal")),
    Feature("julia_fractal: hypercomplex exp, ln, sin, ... pwr", "11",
            words("exp", "ln", "sin", "asin", "cos", "acos", "tan", "atan", "sinh", "asinh",
                  "cosh", "acosh", "tanh", "atanh", "pwr"), inside="julia_fractal"),
    Feature("shape: lathe", None, shape("lathe")),
    Feature("shape: sor", None, shape("sor")),
    Feature("shape: prism", None, shape("prism")),
    Feature("shape: mesh/mesh2/triangle", None, shape("mesh", "mesh2", "triangle",
                                                  "smooth_triangle")),
    Feature("shape: parametric", "11", shape("parametric")),
    Feature("shape: polygon", "11.1", shape("polygon")),
    Feature("shape: poly/cubic/quartic/polynomial", "11", shape("poly", "cubic", "quartic",
                                                              "polynomial")),
    Feature("shape: quadric", None, shape("quadric")),
    Feature("shape: sphere_sweep", "11", shape("sphere_sweep")),
    Feature("shape: superellipsoid", "11", shape("superellipsoid")),
    Feature("shape: text", None, shape("text")),
    Feature("shape: ovus/lemon", "11", shape("ovus", "lemon")),
    Feature("clipped_by/bounded_by", None, words("clipped_by", "bounded_by")),
    Feature("CSG inverse", "11", words("inverse")),
    # --- finishes (issue 12, item 1)
    Feature("finish: phong_size", None, words("phong_size")),
    Feature("finish: metallic amount", None, r"\bmetallic\s+[\d.]"),
    Feature("finish: crand/irid/conserve_energy", None, words("crand", "irid", "conserve_energy")),
    Feature("finish: reflection block/fresnel", None,
            r"\breflection\s*\{|\bfresnel\b|\breflection_exponent\b"),
    Feature("finish: colour ambient/diffuse/emission", None,
            r"\b(?:ambient|diffuse|emission)\s+(?:rgb\w*|colou?r|<|[A-Z])"),
    Feature("finish: albedo", None, words("albedo")),
    Feature("finish: backside diffuse (diffuse a, b)", None, r"\bdiffuse\s+[\d.]+\s*,"),
    Feature("finish: subsurface", None, words("subsurface")),
    # --- transparency, interiors, media (item 2)
    Feature("interior (ior, caustics, fade)", None,
            r"\binterior\s*\{|\bior\b|\bcaustics\b|\bdispersion\b"),
    Feature("media", None, shape("media")),   # density patterns: the pigments'
    # --- patterns and maps (item 3)
    *[Feature(f"pattern: {p}", None if p in _registry_patterns() else "12.3", words(p),
              inside=b) for p in OTHER_PATTERNS for b in PATTERN_BLOCKS],
    Feature("pattern: gradient <vector>", None, r"\bgradient\s+(?![xyz]\b)", inside="pigment"),
    Feature("pattern modifiers (octaves, omega, lambda, frequency, phase, warp, waves)", None,
            words("octaves", "omega", "lambda", "frequency", "phase", "warp", "ramp_wave",
                  "triangle_wave", "sine_wave", "scallop_wave", "cubic_wave", "poly_wave"),
            unless=r"\bfog\s*\{[^{}]*\}"),                # a fog's own (counted as fog's)
    Feature("maps (pigment_map, normal_map, texture_map)", None,
            words("pigment_map", "normal_map", "texture_map")),
    Feature("maps (material_map, slope_map, density_map)", "12.3",
            words("material_map", "slope_map", "density_map")),
    Feature("image_map/bump_map/uv_mapping", "12.3", words("image_map", "bump_map", "uv_mapping",
                                                       "uv_vectors")),
    Feature("normal: turbulence/bump_size/other pattern", None,
            r"\bturbulence\b|\bbump_size\b|\b(?:%s)\b" % "|".join(
                ("agate", "granite", "marble", "wood", "bozo", "spotted", "leopard", "onion",
                 "checker", "gradient", "quilted", "crackle", "hexagon", "brick", "radial",
                 "facets", "cells", "spiral1", "spiral2")), inside="normal"),
    # --- environment and global settings (item 5)
    Feature("sky_sphere", None, shape("sky_sphere")),
    Feature("rainbow", None, shape("rainbow")),
    Feature("fog: octaves/omega/lambda", None, r"\b(?:octaves|omega|lambda)\b", inside="fog"),
    Feature("photons (global_settings)", None, shape("photons"), inside="global_settings"),
    Feature("photons (per object: target, collect, ...)", "12.5", words("target", "collect",
            "pass_through"), inside="photons"),
    Feature("global_settings: charset/max_intersections/number_of_waves/irid/"
            "noise_generator", None,
            words("charset", "max_intersections", "number_of_waves", "irid_wavelength",
                  "noise_generator"), inside="global_settings"),
    # written as POV-Ray has it (3.7 itself ignores it in a scene: a command-line option)
    Feature("global_settings: hf_gray_16", None, words("hf_gray_16"), inside="global_settings"),
    Feature("radiosity: normal/media/always_sample", None,
            words("normal", "media", "always_sample"), inside="radiosity"),
    Feature("radiosity: max_sample", None, words("max_sample"), inside="radiosity"),
    # a scene reads and writes no files of its own: no issue asks for these
    Feature("radiosity: save_file/load_file", "none", words("save_file", "load_file"),
            inside="radiosity"),
    # 3.7 renders an older scene that sets no assumed_gamma with gamma correction off;
    # gencompile's `version` writes the scene's #version line, so POV-Ray does the same
    Feature("#version before 3.7 without assumed_gamma", None,
            r"^(?![\s\S]*\bassumed_gamma\b)[\s\S]*#version\s+3\.[0-6]\b"),
    # --- lights (item 6)
    Feature("light: area_light", None, words("area_light")),
    Feature("light: cylinder/parallel/fade/looks_like/projected_through", None,
            words("cylinder", "parallel", "fade_distance", "fade_power", "looks_like",
                  "projected_through", "media_interaction", "media_attenuation"),
            inside="light_source"),
    # --- cameras (item 7)
    Feature("camera: other projection", None,
            words("ultra_wide_angle", "omnimax", "panoramic", "cylinder", "spherical"),
            inside="camera"),
    Feature("camera: mesh_camera", "12.7", words("mesh_camera"), inside="camera"),
    Feature("camera: focal blur", None, words("aperture", "focal_point", "blur_samples"),
            inside="camera"),
    # `direction` only sets the field of view once look_at is given: written as `angle`
    Feature("camera: direction", None, words("direction"), inside="camera"),
    Feature("camera: right from the image's aspect (image_width/image_height)", None, ASPECT),
    # gencompile keeps them in the camera's right/up/direction/angle only
    Feature("image_width/image_height in expressions", "12.7", words("image_width", "image_height"),
            unless=ASPECT),
    # --- object modifiers
    Feature("object modifiers (no_image, no_reflection, double_illuminate)", "12",
            words("no_image", "no_reflection", "double_illuminate")),
    Feature("#default texture/pigment/normal", None,
            r"(?:#|\b)default\s*\{\s*(?:texture|pigment|normal)"),
    Feature("layered textures", None, r"\btexture\s*\{%s\}\s*texture\s*\{" % NESTED),
    Feature("texture patterns (checker texture ...)", None, r"\b(?:checker|hexagon|brick)\s+texture\b"),
    # --- language (items 8-11)
    Feature("user functions", None, r"\bfunction\s*[\{(]"),
    Feature("arrays", None, r"\barray\s*\["),
    Feature("splines", "12", shape("spline")),
    Feature("seeded rand streams", None, r"\b(?:seed|rand)\s*\("),
    Feature("animation clock", None, words("clock", "frame_number", "initial_clock",
                                         "final_clock", "clock_delta", "clock_on")),
    Feature("string functions", None, r"\b(?:concat|str|chr|substr|strlen|strupr|strlwr|vstr)\s*\("),
    Feature("expression functions (vrotate, vaxis_rotate, select, trace, inside, ...)", "12.8",
            r"\b(?:vrotate|vaxis_rotate|vturbulence|select|trace|inside|min_extent|max_extent|"
            r"eval_pigment|cosh|sinh|tanh|acosh|asinh|atanh|bitwise_and|bitwise_or|div|ln)\s*\("),
    Feature("file I/O (#fopen/#read/#write)", "none", r"#(?:fopen|read|write)\b"),
]


def _call(*names) -> str:
    return r"\b(?:%s)\s*\(" % "|".join(names)


OPENSCAD_FEATURES = [
    Feature("2D: polygon", None, _call("polygon")),
    Feature("2D: circle/square", None, _call("circle", "square")),
    Feature("2D: offset", None, _call("offset")),
    Feature("text", None, _call("text")),
    # the scan blanks strings, so it cannot tell an STL from a DXF by its name: an import
    # counts as an STL/OBJ/3MF one, and REVIEW adds the DXF ones
    Feature("import (STL/OBJ/3MF)", None, _call("import")),
    Feature("import (DXF), dxf_dim, dxf_cross", None, _call("dxf_dim", "dxf_cross")),
    Feature("surface (height field)", None, _call("surface")),
    Feature("polyhedron", None, _call("polyhedron")),
    Feature("linear_extrude", None, _call("linear_extrude")),
    Feature("rotate_extrude", None, _call("rotate_extrude")),
    Feature("hull", None, _call("hull")),
    Feature("minkowski", None, _call("minkowski")),
    Feature("projection", None, _call("projection")),
    Feature("resize", "11.4", _call("resize")),
    Feature("user functions", None, r"\bfunction\s+\w+\s*\("),
    Feature("list comprehensions", None, r"\[\s*(?:for|let|each)\b"),
    Feature("let", None, _call("let")),
    Feature("children()", "12", _call("children")),
    Feature("include/use of other files", None, r"\b(?:include|use)\s*<"),
    Feature("animation $t", None, r"\$t\b"),
    Feature("lists: len, lookup", None, _call("len", "lookup")),
    Feature("list functions concat, search, rands", None, _call("concat", "search", "rands")),
    Feature("string functions (str, chr, ord)", None, _call("str", "chr", "ord")),
    Feature("lists: indexing, list literals", None,
            r"\b(?!(?:translate|rotate|scale|mirror|cube|multmatrix|color|resize)\b)[A-Za-z_]\w*\s*\[|"
            r"=\s*\[\s*\["),
    Feature("is_list/is_num/... type tests", "12.9", r"\bis_(?:list|num|string|undef|bool)\s*\("),
    Feature("per-object $fn/$fa/$fs", None, r"\(\s*[^;]*\$f[nas]\s*="),
    Feature("intersection_for", "12", _call("intersection_for")),
]


# ----------------------------------------------------------------------------- includes

_DECL = re.compile(r"#(?:declare|local)\s+(\w+)\s*=\s*(?:/\*.*?\*/\s*)?(\w*)|#macro\s+(\w+)\s*\(",
                   re.S)
_COLOR_VALUE = ("rgb", "rgbf", "rgbt", "rgbft", "color", "colour", "srgb", "red", "green",
                "blue")
# Identifiers POV-Ray's includes declare for their own use, never named by a scene
_IGNORE = {"Colors_Inc_Temp", "View_POV_Include_Stack"}
_PLAIN_SHAPES = ("box", "sphere", "cylinder", "cone", "torus", "plane", "quadric")
_SHAPE_INCLUDES = {"shapes.inc", "shapes2.inc", "shapes3.inc", "shapesq.inc",
                   "shapes_old.inc"}


def _library_names(include_dir: str, name: str, seen=None) -> dict:
    """identifier -> (kind, file) of what a standard include declares, following the
    includes it makes itself. kind: 'colour', 'macro', or 'other'."""
    seen = set() if seen is None else seen
    if name in seen:
        return {}
    seen.add(name)
    path = os.path.join(include_dir, name)
    if not os.path.exists(path):
        return {}
    with open(path, encoding="latin-1") as f:
        text = f.read()
    out = {}
    for inc in re.findall(r'#include\s+"([^"]+)"', text):
        out.update(_library_names(include_dir, inc, seen))
    for m in _DECL.finditer(text):
        if m.group(3):
            out[m.group(3)] = ("macro", name)
        elif m.group(1) not in _IGNORE:
            value = m.group(2).lower()
            if name == "colors.inc" or value in _COLOR_VALUE:
                kind = "colour"
            elif value in _PLAIN_SHAPES:
                kind = "shape"
            else:
                kind = "other"
            out[m.group(1)] = (kind, name)
    return out


def _gencompile_library() -> set:
    try:
        from gencompile import materials
    except ImportError:          # run with the project's .venv/bin/python
        raise SystemExit("corpus_sample: run it with the project's .venv/bin/python")
    from gencompile import library
    data = library.data()
    return set(materials.COLORS) | set(materials.TEXTURES) | set(materials.METAL_FINISHES) \
        | set(materials.METAL_PIGMENTS) | set(materials.RADIOSITY_PRESETS) \
        | set(data["textures"]) | set(data["pigments"]) | set(data["finishes"]) \
        | set(data["colors"]) | set(data["color_maps"]) | set(data["sky_spheres"])


def library_status(text: str, includes: list, include_dir: str) -> dict:
    """Features for the identifiers a scene uses from POV-Ray's standard includes:
    colours and gencompile's own library items are expressible; macros of the shapes
    includes are geometry (11); any other item is library data or a macro (12)."""
    lib = {}
    for inc in includes:
        lib.update(_library_names(include_dir, inc))
    own = set(re.findall(r"#(?:declare|local)\s+(\w+)", text))
    own |= set(re.findall(r"#macro\s+(\w+)", text))
    known = _gencompile_library()
    out = {}
    for ident in sorted(set(re.findall(r"\b[A-Za-z_]\w*\b", text)) - own):
        if ident not in lib or ident in known:
            continue
        kind, src = lib[ident]
        if kind in ("colour", "shape"):      # written by value: a colour, a plain primitive
            continue
        if kind == "macro":
            out[f"{src} macros"] = "11" if src in _SHAPE_INCLUDES else "12.8"
        else:
            out[f"library data: {src}"] = "11" if src in _SHAPE_INCLUDES else "12.4"
    return out


# ----------------------------------------------------------------------------- review

# Corrections from reading each sampled scene: features the scan finds that the scene does
# not need ("drop"), features it misses ("add": name -> issue), and what was seen ("note").
INVERSE = "CSG inverse"
ASPECT_ONLY = ("`right x*image_width/image_height` is the default camera's right vector "
               "(issue 9 item 15)")
REVIEW: dict = {
    # ---- POV-Ray
    "povray/advanced/blocks/stackerday.pov": {"note": "stacks of blocks placed by rand() "
        "and trace() from arrays, a mesh, text; radiosity; WriteFile branch disabled"},
    "povray/advanced/mist.pov": {"note": "ground fog with omega/lambda/octaves, brick "
        "pattern and normal, ripples with frequency, crand, number_of_waves, sky_sphere"},
    "povray/advanced/teapot/teapot4.pov": {"note": "the teapot as bicubic-patch-derived "
        "triangles and cylinders (teapot_*.inc), T_Gold_3C, S_Cloud1 sky, granite normal"},
    "povray/animations/float2/float2.pov": {"note": "clock-driven spheres labelled with "
        "text built by concat/str; `direction` is an angle"},
    "povray/camera/mesh_camera/meshcam_persp_compare.pov": {"note": "mesh_camera over "
        "vase meshes, area lights, glass interiors; baked images only with use_baking=2"},
    "povray/camera/mesh_camera/meshcam_stereo_demo.pov": {"note": "like "
        "meshcam_persp_compare, with a stereo mesh_camera"},
    "povray/incdemo/texture2.pov": {"note": "a 3x9 array of textures.inc's woods, glasses "
        "and metals on stacks placed by two #while loops"},
    "povray/incdemo/woods/whiteash.pov": {"note": "P_WoodGrain3A with M_WhiteAsh "
        "(whiteash.map, library data); `direction <0,0,3>` is an angle; #version 3.6 "
        "without assumed_gamma is `version: 3.6` (gamma correction off, as in POV-Ray)"},
    "povray/incdemo/woods/wood_8.pov": {"note": "18 layered wood textures (woods.inc, "
        "woodmaps.inc) on testobjs.inc's objects"},
    "povray/incdemo/woods/wood_9.pov": {"note": "as wood_8, another wood"},
    "povray/interior/foglyr2.pov": {"note": "two layered ground fogs with "
        "octaves/omega/lambda; camera without look_at looks along +z; phong_size"},
    "povray/interior/media/hollow3.pov": {"note": "emitting media with a spherical density "
        "(ramp_wave, turbulence) in a hollow sphere; rgbt checker; phong_size"},
    "povray/language/macros/macro2.pov": {"note": "Turn_Me() #declares its argument anew "
        "(a macro used for its side effect on a name). Translated faithfully with a "
        "template whose param Stuff is an object (object{Stuff rotate Axis*Degrees}) and "
        "chained definitions, one name per state of Thing (Thing, Thing_2, Thing_3: SSA "
        "names): the language keeps names immutable, so a use after a call takes the "
        "newest name, and the SDL is #declare Def_Thing_2 = object{Def_Thing rotate ...}, "
        "as POV-Ray itself builds it; a `redefine` would make a name's meaning depend on "
        "document order, which no other part of the language does. " + ASPECT_ONLY},
    "povray/lights/fillite.pov": {"note": "two shadowless lights and a checker plane; "
        "finish.inc's Shiny (translated in tests/corpus/ by value)"},
    "povray/objects/blob1a.pov": {"note": "a blob of two cylinders and a negative sphere"},
    "povray/objects/csg/intee1.pov": {"drop": [INVERSE], "note": "inverse members of an "
        "intersection are a difference; Cylinder_X/Y (shapes_old.inc) are infinite "
        "quadrics, written by value (meshes: level sets within the bounds of the crossed "
        "cylinders); two layered textures, Glossy (finish.inc)"},
    "povray/objects/fractal4.pov": {"note": "a hypercomplex julia_fractal"},
    "povray/portfolio/allobjects.pov": {"note": "every object type, chosen by frame_number "
        "from arrays; html_gen.inc writes an HTML page (#fopen)"},
    "povray/radiosity/cornell.pov": {"note": "the Cornell box of triangles, lit by 3x3 "
        "spotlit area lights with fade_distance/fade_power; the radiosity block itself is "
        "expressible"},
    "povray/templates/Basic_Scenes/Squared_plane_XZ_3D_far.pov": {"note": "template: "
        "axes macro with text and checker textures, raster plane of layered gradient "
        "textures, sky_sphere"},
    "povray/textures/normals/normavg.pov": {"note": "average normals of normal_maps with "
        "scallop/triangle waves; #default pigment; clipped planes"},
    "povray/textures/patterns/agate.pov": {"note": "pignorm.inc's stage (a checker floor, "
        "a back plane, three shapes twice); an agate normal and phong_size block it"},
    "povray/textures/patterns/gradient.pov": {"note": "pignorm.inc's stage; gradient x "
        "pigment and normal, reflection {0.1}, phong_size"},
    "povray/textures/patterns/slopemt_dat_37.pov": {"note": "noise_generator and "
        "hf_gray_16 are global settings (counted there); a layered texture with a "
        "transmitting spherical pattern over wrinkles"},
    "povray/textures/patterns/spotted.pov": {"note": "pignorm.inc's stage; a spotted "
        "normal and phong_size"},
    # ---- OpenSCAD
    "openscad/Advanced/GEB.scad": {"note": "offset text letters extruded and intersected, "
        "projections of the result"},
    "openscad/Advanced/assert.scad": {"note": "size() is a user function around assert(); "
        "the asserts themselves have no geometry"},
    "openscad/Advanced/offset.scad": {"drop": ["children()"], "note": "offset of 2D "
        "shapes, scaled linear_extrude; the % (background) objects are not part of the "
        "export; module outline() and its children() are used once and written out"},
    "openscad/Advanced/surface_image.scad": {"note": "projection(cut) slices of a "
        "surface() of a shipped PNG, extruded"},
    "openscad/Basics/CSG.scad": {"note": "cube/sphere union, intersection, difference; "
        "default $fa/$fs (compared at a common $fn)"},
    "openscad/Basics/LetterBlock.scad": {"note": "a text letter extruded out of a cube"},
    "openscad/Basics/linear_extrude.scad": {"note": "linear_extrude with scale, twist, "
        "slices of squares"},
    "openscad/Basics/projection.scad": {"note": "projection() and projection(cut=true) of "
        "an imported STL"},
    "openscad/Basics/text_on_cube.scad": {"note": "text letters extruded into a cube"},
    "openscad/Functions/functions.scad": {"note": "two user functions (one vector-valued) "
        "placing cubes and spheres in for loops"},
    "openscad/Functions/list_comprehensions.scad": {"note": "polygons from list "
        "comprehensions with let"},
    "openscad/Functions/recursion.scad": {"note": "a recursive factorial function shown as "
        "text"},
    "openscad/Old/example001.scad": {"note": "r_from_dia() is a user function; rotate(90, "
        "axis) with axis vectors"},
    "openscad/Old/example003.scad": {"note": "a union of centred cubes minus three bars"},
    "openscad/Old/example004.scad": {"note": "a cube minus a sphere"},
    "openscad/Old/example007.scad": {"add": {"import (DXF), dxf_dim, dxf_cross": None},
                                     "drop": ["import (STL/OBJ/3MF)"],
                                     "note": "DXF import of three layers (one an open path OpenSCAD closes), a rotate_extrude at its own $fn/$fa/$fs, extrusions"},
    "openscad/Old/example009.scad": {"note": "DXF import, dxf_dim/dxf_cross, twisted "
        "linear_extrude"},
    "openscad/Old/example011.scad": {"drop": ["lists: indexing, list literals"],
        "note": "one polyhedron; its point and face lists are the polyhedron's arguments"},
    "openscad/Old/example016.scad": {"note": "a block minus four rotated copies of a part "
        "that subtracts an imported STL"},
    "openscad/Old/example017.scad": {
        "note": "2D profiles and linear_extrude; its default mode (assembled) needs no "
        "list values: polygon points are literal, `for (alpha = [0, 120, 240])` a repeat "
        "over a list; the rotate_extrude'd bottle is a % background object"},
    "openscad/Old/example019.scad": {"note": "lookup() in a user function sets cylinder "
        "heights"},
    "openscad/Old/example022.scad": {"note": "roundedBox indexes a list of rotations and "
        "the size vector by computed indices (rot[axis], size[(axis+1)%3])"},
    "openscad/Old/example023.scad": {"note": "MCAD's font polygons by search() and "
        "indexing (MCAD ships in openscad-mcad, which openscad depends on)"},
    "openscad/Old/example024.scad": {"drop": ["lists: indexing, list literals"],
        "note": "Menger sponge: a recursive module with a local l = side/3 (written out), "
        "`if (i || j)`; the loop over three rotation vectors is three uses"},
    "openscad/Parametric/sign.scad": {"note": "text on a scaled cylinder sign"},
}
