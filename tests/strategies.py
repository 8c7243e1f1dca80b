"""Hypothesis strategies shared by tests/test_properties.py and bench/fuzz.py."""
from __future__ import annotations

import yaml
from hypothesis import strategies as st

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
                           "White*0.5"])
materials = st.one_of(
    st.sampled_from(["Chrome_Metal", "T_Chrome_5E", "T_Brass_3C", "Red", "Blue"]),
    st.builds(lambda c, r: {"pigment": c, "finish": {"reflection": r, "specular": 0.5}},
              colours, st.sampled_from([0, 0.2, 0.8])),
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
    "translate": vec3, "rotate": vec3, "scale": pos, "material": materials})

leaf_nodes = st.builds(_with_modifiers, primitives, modifiers)
nodes = st.recursive(
    leaf_nodes,
    lambda children: st.builds(
        lambda op, kids, mods: _with_modifiers({op: kids}, mods),
        st.sampled_from(["union", "merge", "intersection", "difference"]),
        st.lists(children, min_size=1, max_size=3), modifiers),
    max_leaves=5)

scenes = st.builds(
    lambda objs, cam: {"camera": {"location": cam, "look_at": [0, 0, 0]},
                       "lights": [{"location": [10, 10, -10]}], "objects": objs},
    st.lists(nodes, min_size=1, max_size=3),
    st.sampled_from([[0, 2, -8], [5, 5, -5], [-6, 3, 2]]))


def scene_text(scene: dict) -> str:
    return yaml.safe_dump(scene, sort_keys=False)
