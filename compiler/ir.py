"""The intermediate representation: plain, typed data that every backend reads.

Coordinates are POV-Ray's (y up, left-handed). Geometric fields are numpy arrays. Inside
an InstanceSet, a field may carry a leading axis of length `count` (one value per
instance) or none (shared by all): `center` is (3,) or (count, 3), `radius` () or
(count,). A generator of 20 001 spheres is one InstanceSet, not 20 001 objects.

Every node keeps the Span of the YAML that made it, so later stages report errors at
the user's line.
"""
from __future__ import annotations

from dataclasses import field

import numpy as np

from . import kinds as _kinds
from .diagnostics import Span
from .lazy_classes import Declarations
from .nodes import Node as _Node

# Each class below is made a dataclass at its first use (see gencompile.lazy_classes).
_declared = Declarations(globals())

# ---------------------------------------------------------------- materials


@_declared
class Color:
    """rgb in [0, 1] (may be batched); `name` keeps a library colour's name for SDL."""

    rgb: np.ndarray
    name: str | None = None
    filter: float = 0.0
    transmit: float = 0.0


@_declared
class Transform:
    """One modifier step, applied in order: translate, rotate (degrees xyz), scale, matrix."""

    op: str
    value: np.ndarray  # (3,) for translate/rotate/scale, (4, 3) for matrix; may be batched
    path: tuple | None = None  # where the scene wrote it (a path in the document)


@_declared
class Pigment:
    """A solid colour, or a pattern (compiler/patterns.py) with a colour or pigment map.

    `color` is always set: a pattern's is the mean of its map, for backends without
    patterns. `args` are the pattern's own arguments, `modifiers` its turbulence,
    octaves, waveform ..., `warps` a list of (warp name, {argument: value}).
    """

    color: Color | None = None
    pattern: str | None = None            # bozo, granite, agate, marble, ...
    color_map: list = field(default_factory=list)   # [(position, Color)]
    turbulence: float | None = None
    transforms: list = field(default_factory=list)
    library: str | None = None            # a library pigment name, e.g. P_Chrome5
    args: dict = field(default_factory=dict)
    modifiers: dict = field(default_factory=dict)
    warps: list = field(default_factory=list)
    pigment_map: list = field(default_factory=list)  # [(position, Pigment)]
    image: "ImageMap | None" = None


@_declared
class ImageMap:
    """A PNG of the scene's folder tree, projected onto the object (POV-Ray's image_map)."""

    path: str                              # the file's real path
    map_type: str = "planar"               # planar, spherical, cylindrical, torus
    interpolate: int | None = None         # 2 bilinear, 4 normalised distance
    once: bool = False


@_declared
class Reflection:
    """POV-Ray's reflection block: `min` colour at facing angles up to `max` at grazing."""

    min: Color
    max: Color | None = None
    fresnel: bool = False
    falloff: float | None = None
    exponent: float | None = None
    metallic: float | None = None


@_declared
class Irid:
    """Iridescence (thin-film interference): amount, film thickness and its turbulence."""

    amount: float
    thickness: float | None = None
    turbulence: float | None = None


@_declared
class Finish:
    """A finish; ambient, diffuse and emission may be a number or a Color, reflection a
    number or a Reflection block, metallic True/False or an amount."""

    ambient: float | Color | None = None
    diffuse: float | Color | None = None
    specular: float | None = None
    roughness: float | None = None
    brilliance: float | None = None
    reflection: float | Reflection | None = None
    metallic: bool | float | None = None
    phong: float | None = None
    emission: float | Color | None = None
    phong_size: float | None = None
    crand: float | None = None
    irid: Irid | None = None
    conserve_energy: bool | None = None
    library: str | None = None            # e.g. F_MetalE; the fields hold its values
    sdl_extra: tuple = ()                 # library finish keywords without a field, as SDL
    albedo: tuple = ()                    # which of diffuse, specular, phong are albedos
    translucency: Color | None = None     # subsurface { translucency ... }
    diffuse_back: float | None = None     # diffuse's backside amount (`diffuse 0.6, 0.3`)

    FIELDS = ("ambient", "diffuse", "specular", "roughness", "brilliance", "reflection",
              "metallic", "phong", "emission", "phong_size", "crand", "irid",
              "conserve_energy")


@_declared
class Normal:
    """A normal pattern with its bump size (`amount`), or a map of normals."""

    pattern: str                          # any normal pattern of compiler/patterns.py
    amount: float | None
    transforms: list = field(default_factory=list)
    args: dict = field(default_factory=dict)
    modifiers: dict = field(default_factory=dict)
    warps: list = field(default_factory=list)
    normal_map: list = field(default_factory=list)   # [(position or weight, Normal)]


@_declared
class Material:
    """A texture: optional library base, with pigment/finish/normal on top of it.

    A library material (`Chrome_Metal`) is `library` set and its values resolved into
    pigment and finish, so mesh backends can read them; an override (`base` plus
    `pigment`) keeps the library name and replaces what is given.
    """

    library: str | None = None
    pigment: Pigment | None = None
    finish: Finish | None = None
    normal: Normal | None = None
    overrides: tuple = ()                 # which parts the user gave on top of `library`
    self_lit: bool = False
    layers: list = field(default_factory=list)       # a layered texture: its layers, bottom first
    map_pattern: Pigment | None = None    # a texture_map's pattern, modifiers, transforms
    texture_map: list = field(default_factory=list)  # [(position, Material)]
    sdl_extra: tuple = ()                 # library parts without a field (interior), as SDL
    interior: "Interior | None" = None


@_declared
class Media:
    """A participating medium inside a hollow object (POV-Ray `media`); `density` is a
    list of Pigments written as `density` blocks (their patterns are the pigments')."""

    absorption: Color | None = None
    emission: Color | None = None
    scattering: tuple | None = None       # (type 1..5, Color, eccentricity | None, extinction | None)
    density: list = field(default_factory=list)
    method: int | None = None
    intervals: int | None = None
    samples: tuple | None = None          # (min, max)
    confidence: float | None = None
    variance: float | None = None
    ratio: float | None = None
    jitter: float | None = None
    aa_level: int | None = None
    aa_threshold: float | None = None
    transforms: list = field(default_factory=list)


@_declared
class Interior:
    """What is inside an object: refraction, dispersion, fading, caustics, media."""

    ior: float | None = None
    caustics: float | None = None
    dispersion: float | None = None
    dispersion_samples: int | None = None
    fade_distance: float | None = None
    fade_power: float | None = None
    fade_color: Color | None = None
    media: list = field(default_factory=list)


# ---------------------------------------------------------------- geometry


# Node (span, material, transforms, flags) is in .nodes; each kind's class (Sphere, Box,
# ..., CSG) is made from its declaration in .kinds at its first use, and found here under
# its name (see __getattr__).
Node = _Node


@_declared(eq=False)
class Definition:
    """A named object without parameters, expanded once and shared by every use."""

    name: str
    body: Node
    span: Span
    dimension: int = 3        # 2: a 2D region, used only inside sweeps' profiles


@_declared(eq=False)
class Use(Node):
    """A reference to a shared Definition, with its own modifiers and material."""

    definition: Definition = None


@_declared(eq=False)
class InstanceSet(Node):
    """`count` copies of `template`, whose batched fields give each copy its values.

    Inside a CSG node, an instance set stands for its `count` members in place, as a
    POV-Ray `#while` loop inside the CSG does.
    """

    count: int = 0
    template: Node = None
    literal: object = None   # a LiteralRun (gencompile.expand.runs): siblings written out one by one


@_declared(eq=False)
class TriangleMesh(Node):
    """A closed triangle mesh a lowering pass made from a kind the backend lacks
    (POV-Ray: mesh2). `source` is the kind it stands for."""

    vertices: np.ndarray = None           # (V, 3)
    triangles: np.ndarray = None          # (T, 3) int, outward (POV-Ray's frame)
    source: str = ""



def __getattr__(name: str):
    """A class of this module or a kind's IR class (made at its first use), or
    PRIMITIVES: the classes of the kinds without children, one leaf of a CSG tree each."""
    value = _declared.make(name)
    if value is not None:
        return value
    if name in _kinds.CLASS_KINDS:
        value = _kinds.node_class(name)
    elif name == "PRIMITIVES":
        value = tuple(k.node for k in _kinds.KINDS.values() if not k.family)
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_declared.names()) | set(_kinds.CLASS_KINDS)
                  | {"PRIMITIVES"})


# ---------------------------------------------------------------- the scene


@_declared
class FocalBlur:
    """A camera's depth of field: aperture, focal point and its sampling."""

    aperture: float
    focal_point: np.ndarray
    blur_samples: tuple = (None, None)    # (min, max) or (count, None)
    confidence: float | None = None
    variance: float | None = None


@_declared
class Camera:
    """The camera: its kind, placement and POV-Ray's optional camera keywords."""

    kind: str = "perspective"             # perspective, orthographic, fisheye, ... (CAMERA_KINDS)
    location: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -5.0]))
    look_at: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angle: float | None = None
    up: np.ndarray | None = None
    right: np.ndarray | None = None
    sky: np.ndarray | None = None
    transforms: list = field(default_factory=list)   # applied after look_at
    normal: Normal | None = None
    span: Span | None = None
    direction: np.ndarray | None = None
    cylinder_type: int | None = None      # 1..4 for kind "cylinder"
    focal_blur: FocalBlur | None = None
    look_at_given: bool = True            # False: POV-Ray's own +z (or `direction`) view
    sdl: dict = field(default_factory=dict)   # right/up/direction/angle kept as SDL
                                              # expressions (image_width, image_height)


CAMERA_KINDS = ("perspective", "orthographic", "fisheye", "ultra_wide_angle", "omnimax",
                "panoramic", "cylinder", "spherical")


@_declared
class Spotlight:
    """A light's spotlight cone: where it points, its radius, falloff and tightness."""

    point_at: np.ndarray
    radius: float | None = None
    falloff: float | None = None
    tightness: float | None = None
    cylinder: bool = False                # POV-Ray's cylinder light: parallel spot rays


@_declared
class AreaLight:
    """A rectangle (or with `circular`, an ellipse) of size1 x size2 point lights."""

    axis1: np.ndarray
    axis2: np.ndarray
    size1: int
    size2: int
    adaptive: int | None = None
    jitter: bool = False
    circular: bool = False
    orient: bool = False


@_declared
class Light:
    """A light source: a point light, or with `spotlight`, `area` or `parallel` set,
    that kind of light."""

    location: np.ndarray
    color: Color
    spotlight: Spotlight | None = None
    shadowless: bool = False
    span: Span | None = None
    area: AreaLight | None = None
    fade_distance: float | None = None
    fade_power: float | None = None
    parallel: bool = False
    point_at: np.ndarray | None = None    # a parallel light's direction (without a spotlight)
    looks_like: Node | None = None
    projected_through: Node | None = None
    media_interaction: bool | None = None
    media_attenuation: bool | None = None
    photons: dict | None = None           # reflection, refraction, area_light switches


@_declared
class Fog:
    """A fog: constant, or ground fog (`ground`) with its offset and altitude."""

    distance: float
    color: Color
    ground: bool = False                  # POV-Ray fog_type 2
    offset: float | None = None
    alt: float | None = None
    turbulence: np.ndarray | None = None
    up: np.ndarray | None = None
    octaves: int | None = None
    omega: float | None = None
    lambda_: float | None = None
    turb_depth: float | None = None
    transforms: list = field(default_factory=list)
    span: Span | None = None


@_declared
class SkySphere:
    """Pigment layers on the sphere at infinity, the first one innermost (POV-Ray order)."""

    pigments: list
    emission: Color | None = None
    transforms: list = field(default_factory=list)
    span: Span | None = None


@_declared
class Rainbow:
    """A rainbow: its direction, angle, width and colour map (POV-Ray `rainbow`)."""

    direction: np.ndarray
    angle: float
    width: float
    distance: float
    color_map: list                       # [(position, Color)]
    jitter: float | None = None
    up: np.ndarray | None = None
    arc_angle: float | None = None
    falloff_angle: float | None = None
    span: Span | None = None


@_declared
class Photons:
    """global_settings photons: spacing or count, and the rest of its keywords."""

    spacing: float | None = None
    count: int | None = None
    values: dict = field(default_factory=dict)


@_declared
class Radiosity:
    preset: str | None                    # e.g. Radiosity_Normal, or None for explicit values
    values: dict                          # POV-Ray radiosity keywords -> numbers
    normal: bool | None = None            # radiosity sees normal perturbations
    media: bool | None = None             # radiosity sees media
    always_sample: bool | None = None


@_declared
class Settings:
    """global_settings: the values the scene gives (None: POV-Ray's default)."""

    max_trace_level: int | None = None
    assumed_gamma: float | None = None
    ambient_light: Color | None = None
    radiosity: Radiosity | None = None
    photons: Photons | None = None
    charset: str | None = None
    max_intersections: int | None = None
    irid_wavelength: Color | None = None
    number_of_waves: int | None = None
    noise_generator: int | None = None
    hf_gray_16: bool | None = None
    mm_per_unit: float | None = None
    subsurface: tuple | None = None       # (samples a, b or None, radiosity bool or None)


@_declared
class Scene:
    """A whole scene: camera, lights, settings, objects and the atmosphere."""

    source_file: str
    camera: Camera
    lights: list
    settings: Settings
    objects: list
    background: Color | None = None
    fog: Fog | None = None
    default_finish: Finish | None = None
    fogs: list = field(default_factory=list)          # further fogs after `fog`, in order
    sky_sphere: SkySphere | None = None
    rainbows: list = field(default_factory=list)
    media: list = field(default_factory=list)         # atmospheric media (ir.Media)
    definitions: list = field(default_factory=list)   # Definitions in first-use order
    params: dict = field(default_factory=dict)
    default_pigment: Pigment | None = None            # #default { pigment ... }
    default_normal: Normal | None = None              # #default { normal ... }
    version: float | None = None                      # #version (3.7 unless given)


def transform_matrix(t: Transform) -> np.ndarray:
    """The 4x4 (column-vector, p' = M p) matrix of one unbatched Transform."""
    m = np.eye(4)
    v = np.asarray(t.value, dtype=float)
    if t.op == "translate":
        m[:3, 3] = v
    elif t.op == "scale":
        m[:3, :3] = np.diag(v)
    elif t.op == "rotate":
        # POV-Ray rotates about x, then y, then z, by degrees, left-handed.
        ax, ay, az = np.radians(v)
        cx, sx, cy, sy, cz, sz = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay), np.cos(az), np.sin(az)
        rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
        ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
        rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
        m[:3, :3] = rz @ ry @ rx
    elif t.op == "matrix":
        m[:3, :3] = v[:3, :].T
        m[:3, 3] = v[3, :]
    else:
        raise ValueError(t.op)
    return m


def compose(transforms) -> np.ndarray:
    """The 4x4 matrix of a list of unbatched Transforms applied in order."""
    m = np.eye(4)
    for t in transforms:
        m = transform_matrix(t) @ m
    return m


_declared.seal()
