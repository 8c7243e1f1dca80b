"""Templates' object params: an object given as a template argument (a mapping with its
kind), used in the body by the param's name like a definition; chained definitions
(SSA names) in place of POV-Ray's re-#declared identifiers (macro2.pov)."""
import pytest

import gencompile
from gencompile.diagnostics import ExpandError

HEAD = "camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\n"
TURN = ("  Turn_Me:\n    params: [Stuff, Degrees, Axis]\n    Stuff:\n"
        "    rotate: Axis*Degrees\n")


def sdl_of(text, target="pov"):
    return gencompile.compile(gencompile.load_string(HEAD + text, "o.yaml"), target)


def test_object_param_and_chained_definitions():
    sdl = sdl_of("define:\n" + TURN
                 + "  Thing: {cone: {base: 0, base_radius: 0.5, cap: y, cap_radius: 0}}\n"
                   "  Thing_2: {Turn_Me: {Stuff: {Thing: }, Degrees: -90, Axis: x}}\n"
                   "  Thing_3: {Turn_Me: {Stuff: {Thing_2: }, Degrees: -90, Axis: y}}\n"
                   "objects:\n  - Thing_3:\n    translate: x\n")
    assert "#declare Def_Thing_2 = object { Def_Thing rotate <-90, 0, 0> }" in sdl
    assert "#declare Def_Thing_3 = object { Def_Thing_2 rotate <0, -90, 0> }" in sdl
    assert "object { Def_Thing_3 translate <1, 0, 0> }" in sdl


def test_object_argument_is_expanded_where_the_call_wrote_it():
    # `r` of the argument is the caller's loop variable; the object param passes through
    # a second template; a call with an object argument inside a repeat
    sdl = sdl_of("define:\n" + TURN
                 + "  Twice:\n    params: [S]\n    union:\n"
                   "      - Turn_Me: {Stuff: {S: }, Degrees: 90, Axis: y}\n"
                   "      - S:\n        translate: y\n"
                   "objects:\n  - Twice: {S: {box: {corner1: 0, corner2: 1}}}\n"
                   "  - repeat: {r: [1, 2]}\n"
                   "    Turn_Me: {Stuff: {sphere: {radius: r}, translate: x}, Degrees: r*30, "
                   "Axis: z}\n")
    assert "box { <0, 0, 0>, <1, 1, 1> rotate <0, 90, 0> }" in sdl
    assert "box { <0, 0, 0>, <1, 1, 1> translate <0, 1, 0> }" in sdl
    assert "sphere { <0, 0, 0>, 1 translate <1, 0, 0> rotate <0, 0, 30> }" in sdl
    assert "sphere { <0, 0, 0>, 2 translate <1, 0, 0> rotate <0, 0, 60> }" in sdl


def test_object_params_on_mesh_targets():
    out = sdl_of("define:\n" + TURN + "objects:\n"
                 "  - Turn_Me: {Stuff: {box: {corner1: 0, corner2: [2, 1, 1]}}, Degrees: 90, "
                 "Axis: z}\n", "stl")
    import io
    import trimesh
    mesh = trimesh.load(io.BytesIO(next(iter(out.values())) if isinstance(out, dict) else out),
                        file_type="stl")
    assert mesh.volume == pytest.approx(2.0)
    # turned 90 degrees about z: x within [-1, 0] (the STL's z is the scene's y, 0..2)
    assert mesh.bounds[:, 0].tolist() == pytest.approx([-1, 0], abs=1e-6)
    assert mesh.bounds[:, 2].tolist() == pytest.approx([0, 2], abs=1e-6)


@pytest.mark.parametrize("body, call, message", [
    ("    sphere: {radius: S}\n", "{S: {sphere: {radius: 1}}}",
     "expected a number here, but the expression gives an object"),
    ("    S: {radius: 1}\n", "{S: {sphere: {radius: 1}}}",
     "'S' is an object param: it takes no arguments"),
    ("    S:\n", "{S: 3}", "'S' holds a number, not an object"),
])
def test_object_param_errors(body, call, message):
    with pytest.raises(ExpandError) as e:
        sdl_of("define:\n  T:\n    params: [S]\n" + body + f"objects:\n  - T: {call}\n")
    assert message in str(e.value)
