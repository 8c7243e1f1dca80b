"""Hypothesis strategies shared by tests/test_properties.py and bench/fuzz.py."""
from __future__ import annotations

import yaml
from hypothesis import strategies as st

from gencompile import patterns as _patterns

EXPR_TOKENS = ["1", "0", "2.5", "1e3", ".5", "t", "x", "y", "z", "pi", "s", "+", "-", "*", "/",
               "%", "^", "(", ")", "[", "]", ",", "<", ">=", "==", "&&", "||", "!", " ",
               "sin(", "sqrt(", "max(", "vlength(", "if(", "rand(", "__", ".", "'", "lambda",
               "for", "import", "os", ":", "=", "{", "}", "#", "\\", "\n", "9" * 400]

expressions = st.one_of(
    st.lists(st.sampled_from(EXPR_TOKENS), max_size=30).map("".join),
    st.text(max_size=60),
)

YAML_TOKENS = ["objects:", "\n", "  ", "- ", "sphere:", "{", "}", "[", "]", ",", ": ", "radius",
               "1", "-1", "'sin(t)'", "&a", "*a", "repeat:", "t:", "from: 0", "to: 3",
               "union:", "define:", "params:", "material:", "Red", "!!str", "? ", "|", ">",
               "\t", "#", "null", "true", "camera:", "location:", "[0, 0, -5]", "%YAML 1.2",
               "---", "...", "\"", "'", "\\x00", "é", "\ufeff"]

yaml_texts = st.one_of(
    st.lists(st.sampled_from(YAML_TOKENS), max_size=40).map("".join),
    st.text(max_size=200),
)
yaml_bytes = st.one_of(st.binary(max_size=300), yaml_texts.map(lambda s: s.encode("utf-8")))

# ---------------------------------------------------------------- valid scenes

pos = st.floats(0.1, 3, allow_nan=False).map(lambda v: round(v, 3))
coord = st.floats(-3, 3, allow_nan=False).map(lambda v: round(v, 3))
vec3 = st.lists(coord, min_size=3, max_size=3)
colours = st.sampled_from(["Red", "Green", "Blue", "White", "Yellow", "[0.2, 0.4, 0.6]",
                           "White*0.5", [0.9, 0.5, 0.1], [0.2, 0.8, 0.4, 0, 0.3]])
# The registry's pigment patterns that need no argument (gradient's direction ...) and take
# a colour map (average takes a pigment_map).
PATTERNS = [p for p in _patterns.names_for("pigment")
            if p not in _patterns.REQUIRED and p != "average"]
NORMALS = ["bumps", "dents", "wrinkles", "ripples", "waves"]
FINISH_BASES = ["F_MetalA", "F_MetalB", "F_MetalC", "F_MetalD", "F_MetalE"]
amount = st.sampled_from([0, 0.1, 0.5, 1])


def _pigment(pattern, turb, scale):
    n = _patterns.PATTERNS[pattern].entries
    cmap = [[0, c] for c in ["Red", "Blue", "White", "Green", "Black", "Yellow"][:n]] if n \
        else [[0, "Red"], [0.5, "White"], [1, [0, 0, 1]]]
    p = {"pattern": pattern, "color_map": cmap, "scale": scale}
    if turb:
        p["turbulence"] = turb
    return p


pigments = st.one_of(colours, st.builds(_pigment, st.sampled_from(PATTERNS),
                                        st.sampled_from([0, 0.5]), pos))
finishes = st.one_of(
    st.sampled_from(FINISH_BASES),
    st.fixed_dictionaries({}, optional={
        "base": st.sampled_from(FINISH_BASES), "ambient": amount, "diffuse": amount,
        "specular": amount, "roughness": st.sampled_from([0.01, 0.05]),
        "brilliance": st.sampled_from([1, 6]), "reflection": amount,
        "metallic": st.one_of(st.booleans(), amount), "phong": amount, "emission": amount,
        "phong_size": st.sampled_from([1, 40, 200]), "crand": st.sampled_from([0, 0.1]),
        "conserve_energy": st.booleans(),
        "irid": st.sampled_from([0.2, {"amount": 0.3, "thickness": 0.5}])}))
normals = st.builds(lambda k, a, sc: {k: a, "scale": sc}, st.sampled_from(NORMALS), amount, pos)
materials = st.one_of(
    st.sampled_from(["Chrome_Metal", "T_Chrome_5E", "T_Brass_3C", "Red", "Blue"]),
    st.builds(lambda c, r: {"pigment": c, "finish": {"reflection": r, "specular": 0.5}},
              colours, st.sampled_from([0, 0.2, 0.8])),
    st.fixed_dictionaries({}, optional={
        "base": st.sampled_from(["Chrome_Metal", "T_Copper_2A"]), "pigment": pigments,
        "finish": finishes, "normal": normals}),
)


def _distinct_ends(p, q):
    return q if any(abs(a - b) > 0.05 for a, b in zip(p, q)) else [p[0] + 1, p[1], p[2]]


primitives = st.one_of(
    st.builds(lambda c, r: {"sphere": {"center": c, "radius": r}}, vec3, pos),
    st.builds(lambda a, s: {"box": {"corner1": a, "corner2": [a[0] + s, a[1] + s / 2, a[2] + s]}},
              vec3, pos),
    st.builds(lambda a, b, r: {"cylinder": {"base": a, "cap": _distinct_ends(a, b), "radius": r}},
              vec3, vec3, pos),
    st.builds(lambda a, b, r: {"cone": {"base": a, "base_radius": r, "cap": _distinct_ends(a, b),
                                        "cap_radius": 0}}, vec3, vec3, pos),
    st.builds(lambda r: {"torus": {"major": r + 1, "minor": r / 2}}, pos),
    st.builds(lambda n, r: {"repeat": {"t": {"from": 0, "to": 1, "count": n}},
                            "sphere": {"center": "[t*2, sin(t*pi), 0]", "radius": r}},
              st.integers(1, 12), pos),
)


def _with_modifiers(node, mods):
    node = dict(node)
    node.update(mods)
    return node


modifiers = st.fixed_dictionaries({}, optional={
    "translate": vec3, "rotate": vec3, "scale": st.one_of(pos, st.lists(pos, min_size=3, max_size=3)),
    "material": materials, "hollow": st.booleans(), "no_shadow": st.booleans(),
    "matrix": st.just([1, 0, 0, 0.2, 1, 0, 0, 0, 1, 0, 0.5, 0]),
    "transform": st.just([{"rotate": [0, 30, 0]}, {"translate": [0.5, 0, 0]}, {"scale": 1.2}])})

leaf_nodes = st.builds(_with_modifiers, primitives, modifiers)
nodes = st.recursive(
    leaf_nodes,
    lambda children: st.one_of(
        st.builds(lambda op, kids, mods: _with_modifiers({op: kids}, mods),
                  st.sampled_from(["union", "merge", "intersection", "difference"]),
                  st.lists(children, min_size=1, max_size=3), modifiers),
        st.builds(lambda op, kid, n, d: {op: [kid, {"plane": {"normal": n, "distance": d}}]},
                  st.sampled_from(["intersection", "difference"]), children,
                  st.sampled_from(["y", [1, 1, 0], "-z"]), st.sampled_from([0, 0.5])),
        st.builds(lambda c, a, b: {"if": c, "then": a, "else": b},
                  st.sampled_from(["1", "0", "k > 1"]), children, children),
        st.builds(lambda kid: {"repeat": {"i": [0, 1, 2]}, "union": [kid], "translate": "[i, 0, 0]"},
                  children),
    ),
    max_leaves=5)

cameras = st.builds(
    lambda kind, loc, extra: {"type": kind, "location": loc, **extra},
    st.sampled_from(["perspective", "orthographic", "fisheye", "ultra_wide_angle", "omnimax",
                     "panoramic", "spherical"]),
    st.sampled_from([[0, 2, -8], [5, 5, -5], [-6, 3, 2]]),
    st.fixed_dictionaries({"look_at": st.just([0, 0, 0])}, optional={
        "angle": st.sampled_from([40, 90]), "sky": st.just([0, 1, 0.1]),
        "up": st.just([0, 1, 0]), "right": st.just([1.5, 0, 0]),
        "rotate": st.just([0, 10, 0]), "normal": st.just({"bumps": 0.05, "scale": 0.5}),
        "direction": st.just([0, 0, 1.5])}))
lights = st.lists(st.one_of(
    st.just({"location": [10, 10, -10]}),
    st.builds(lambda c, sh: {"location": [-5, 8, -5], "color": c, "shadowless": sh},
              colours, st.booleans()),
    st.just({"location": [0, 10, 0], "color": "White*0.8",
             "spotlight": {"point_at": [0, 0, 0], "radius": 10, "falloff": 20, "tightness": 5}})),
    min_size=1, max_size=3)
settings = st.fixed_dictionaries({}, optional={
    "max_trace_level": st.sampled_from([5, 25]), "assumed_gamma": st.just(1.0),
    "ambient_light": colours,
    "radiosity": st.one_of(st.sampled_from(["Radiosity_Fast", "Radiosity_Debug"]),
                           st.just({"preset": "Radiosity_Debug", "count": 20}))})
environments = st.fixed_dictionaries({}, optional={
    "background": colours,
    "fog": st.one_of(st.just({"distance": 20, "color": [0.9, 0.9, 1]}),
                     st.just({"type": "ground", "distance": 5, "color": "White",
                              "offset": 0.5, "alt": 1, "turbulence": [0.5, 0.2, 0.5]}))})
DEFINITIONS = {"ball": {"sphere": {"radius": 0.4}},
               "stack": {"params": {"n": 2, "c": [0, 0, 0]}, "if": "n > 0",
                         "then": {"union": [{"box": {"corner1": "c", "corner2": "c + [1, 0.3, 1]"}},
                                            {"stack": {"n": "n - 1", "c": "c + 0.3*y"}}]},
                         "else": {"ball": None, "translate": "c"}}}
uses = st.builds(lambda which, mods: _with_modifiers(which, mods),
                 st.sampled_from([{"ball": None}, {"stack": {"n": 2}}, {"stack": {"n": "k"}}]),
                 modifiers)


def _scene(objs, cam, lights_, settings_, env, default):
    scene = {"params": {"k": 2}, "camera": cam, "lights": lights_, "define": DEFINITIONS,
             "objects": objs}
    for key, value in (("settings", settings_), ("environment", env), ("default", default)):
        if value:
            scene[key] = value
    return scene


scenes = st.builds(
    _scene, st.lists(st.one_of(nodes, uses), min_size=1, max_size=3), cameras, lights,
    settings, environments,
    st.one_of(st.just({}), st.builds(lambda f: {"finish": f}, finishes)))


def scene_text(scene: dict) -> str:
    return yaml.safe_dump(scene, sort_keys=False)

# ---------------------------------------------------------------- generative scenes
#
# Generators, templates (called alone, in sibling groups, recursively), conditions that
# differ per instance, per-instance colours and shared definitions: what the batched
# expansion vectorises and the per-member expansion does value by value.

small = st.integers(-3, 3)
exprs_t = st.sampled_from(["t", "t*2 - 1", "sin(t*pi)", "a", "a + t", "b*0.5", "k"])
exprs_num = st.sampled_from(["0.3", "0.2 + 0.1*abs(a)", "0.1 + rand(a + 7)*0.3", "0.25"])


def _vec_expr(e1, e2, e3):
    return f"[{e1}, {e2}, {e3}]"


gen_vectors = st.builds(_vec_expr, st.sampled_from(["a", "a*2", "t", "0", "k"]),
                        st.sampled_from(["b", "0", "t + 1", "a - b"]),
                        st.sampled_from(["0", "1", "b*t", "k*0.5"]))
gen_colours = st.sampled_from(["Red", "[0.5, 0.5, 0.5]", "[abs(sin(a)), 0.2, 0.8]",
                               "White*(0.5 + 0.1*abs(b))"])
gen_materials = st.one_of(st.sampled_from(["Chrome_Metal", "Blue", "T_Brass_3C"]),
                          st.builds(lambda c: {"pigment": c}, gen_colours))
gen_modifiers = st.fixed_dictionaries({}, optional={
    "translate": gen_vectors, "scale": st.sampled_from([2, "1 + abs(a)*0.1", "[1, 2, 1]"]),
    "rotate": st.sampled_from([[0, 30, 0], "[a*10, 0, b*5]"]), "material": gen_materials,
    "hollow": st.just(True)})

gen_primitives = st.one_of(
    st.builds(lambda c, r: {"sphere": {"center": c, "radius": r}}, gen_vectors, exprs_num),
    st.builds(lambda c: {"box": {"corner1": c, "corner2": "[a + 1, b + 2, 3]"}},
              st.just("[a, b, -1]")),
    st.builds(lambda r: {"cylinder": {"base": "[a, 0, b]", "cap": "[a, 1 + abs(b), b]",
                                      "radius": r}}, exprs_num),
    st.builds(lambda r: {"torus": {"major": "1 + abs(a)", "minor": r}}, exprs_num),
    st.just({"plane": {"normal": "[0, 1, 0]", "distance": "a"}}),
)


def _generative_node(children):
    """A node in scope of the names a, b (numbers) and t, k (loop variables or params)."""
    return st.one_of(
        st.builds(lambda p, m: {**p, **m}, gen_primitives, gen_modifiers),
        st.builds(lambda op, kids, m: {op: kids, **m},
                  st.sampled_from(["union", "union", "merge", "intersection", "difference"]),
                  st.lists(children, min_size=1, max_size=3), gen_modifiers),
        st.builds(lambda cond, then, other, m: {"if": cond, "then": then,
                                                **({"else": other} if other else {}), **m},
                  st.sampled_from(["a > 0", "t > 0.5", "k % 2", "b < a"]), children,
                  st.one_of(st.none(), children), gen_modifiers),
        st.builds(lambda spec, body, m: {"repeat": spec, **body, **m},
                  st.sampled_from([{"k": {"from": 0, "to": 2}}, {"k": [1, 3]},
                                   {"k": {"from": 0, "to": "abs(a)"}}]),
                  children.filter(lambda d: "repeat" not in d), gen_modifiers),
        st.builds(lambda args, m: {"piece": args, **m},
                  st.fixed_dictionaries({"a": st.sampled_from(["a + 1", "t", "k", "-a"]),
                                         "b": st.sampled_from(["b", "t*2", "1"])}),
                  gen_modifiers),
        st.builds(lambda calls: {"union": [{"piece": c} for c in calls]},
                  st.lists(st.fixed_dictionaries({"a": st.sampled_from(["a", "t", "k - 1"]),
                                                  "b": st.sampled_from(["b + 1", "t"])}),
                           min_size=2, max_size=4)),
        st.builds(lambda m: {"fixed": None, **m}, gen_modifiers),
    )


gen_nodes = st.recursive(st.builds(lambda p, m: {**p, **m}, gen_primitives, gen_modifiers),
                         _generative_node, max_leaves=6)

gen_bodies = st.recursive(st.builds(lambda p, m: {**p, **m}, gen_primitives, gen_modifiers),
                          lambda kids: st.one_of(
                              st.builds(lambda op, ks: {op: ks},
                                        st.sampled_from(["union", "intersection"]),
                                        st.lists(kids, min_size=1, max_size=2)),
                              st.builds(lambda th, el: {"if": "a > b", "then": th, "else": el},
                                        kids, kids)),
                          max_leaves=3)

generative_scenes = st.builds(
    lambda piece, fixed, objs: {
        "params": {"a": 1, "b": 0.5, "t": 0.25, "k": 2},
        "define": {"piece": {"params": {"a": 0, "b": 1}, **piece}, "fixed": fixed},
        "objects": [{"repeat": {"t": {"from": 0, "to": 1, "count": n}}, **o} if n else o
                    for n, o in objs]},
    gen_bodies, gen_bodies.filter(lambda d: "if" not in d),
    st.lists(st.tuples(st.sampled_from([0, 3, 5]), gen_nodes), min_size=1, max_size=3))
