"""julia_fractal: POV-Ray's object in SDL; on the mesh targets the level set of the escape
field, whose inside is POV-Ray's own (checked point by point against POV-Ray's inside())
and whose volume converges to the set's."""
import io
import shutil
import subprocess

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile.diagnostics import GenCompileError
from gencompile.julia import escape_field
from gencompile.mesh import Quality, print_solids

from conftest import requires

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
HEAD = "camera: {location: [0, 0, -5], look_at: [0, 0, 0]}\nobjects:\n"
QUATERNION = "  - julia_fractal: {parameter: [-0.083, 0, -0.83, -0.025], max_iteration: 8}\n"


def doc(body):
    return gencompile.load_string(HEAD + body, "j.yaml")


def values(**kw):
    v = {"parameter": [-0.083, 0, -0.83, -0.025], "slice": [0, 0, 0, 1], "distance": 0,
         "algebra": "quaternion", "function": "sqr", "max_iteration": 8}
    v.update(kw)
    return v


def test_julia_fractal_is_povrays_object():
    sdl = gencompile.compile(doc("  - julia_fractal: {parameter: [-.745, 0, .113, .05], "
                                 "algebra: hypercomplex, max_iteration: 9, slice: [0, 0, 1, 1], "
                                 "distance: 0.2}\n    scale: [1, 2, 1]\n"))
    assert ("julia_fractal {\n  <-0.745, 0, 0.113, 0.05>\n  hypercomplex sqr\n"
            "  max_iteration 9\n  precision 20\n  slice <0, 0, 1, 1>, 0.2\n"
            "  scale <1, 2, 1>\n}") in sdl


@needs_povray
@pytest.mark.parametrize("algebra, function, c, slice_, distance", [
    ("quaternion", "sqr", [-0.083, 0, -0.83, -0.025], [0, 0, 0, 1], 0),
    ("quaternion", "cube", [-0.2, 0.4, 0.1, 0], [0, 0, 0, 1], 0),
    ("hypercomplex", "sqr", [-0.745, 0, 0.113, 0.05], [0, 0, 0, 1], 0),
    ("hypercomplex", "cube", [-0.745, 0, 0.113, 0.05], [0.3, 0, 0, 1], 0.1),
    ("hypercomplex", "reciprocal", [-0.3, 0.4, 0.1, 0.2], [0.2, 0, 0.3, 1], 0.1),
])
def test_the_inside_is_povrays(algebra, function, c, slice_, distance, tmp_path):
    rng = np.random.default_rng(7)
    points = rng.uniform(-2, 2, (300, 3))
    ours = escape_field(points, values(parameter=c, slice=slice_, distance=distance,
                                       algebra=algebra, function=function)) > 0
    vec = lambda a: "<" + ", ".join("%.17g" % x for x in a) + ">"
    sdl = (f"#declare F = julia_fractal {{ {vec(c)} {algebra} {function} max_iteration 8 "
           f"slice {vec(slice_)}, {distance} }}\n#fopen O \"inside.txt\" write\n"
           + "".join(f"#write(O, inside(F, {vec(p)}), \"\\n\")\n" for p in points)
           + "#fclose O\n")
    (tmp_path / "inside.pov").write_text(sdl)
    subprocess.run(["povray", "+Iinside.pov", "+W1", "+H1", "-D", "-GA", "+O-"], cwd=tmp_path,
                   capture_output=True, timeout=60)
    theirs = np.array([float(x) for x in (tmp_path / "inside.txt").read_text().split()]) > 0
    assert len(theirs) == len(points)
    assert 0 < theirs.sum() < len(points)             # the sample straddles the surface
    assert np.array_equal(ours, theirs)


def test_the_mesh_volume_converges_to_the_sets():
    rng = np.random.default_rng(0)
    points = rng.uniform(-2, 2, (1_000_000, 3))
    exact = float(np.mean(escape_field(points, values()) > 0)) * 64     # +-0.2% (1 sigma)
    errors = []
    for segments in (24, 48):
        ev = print_solids(gencompile.build(doc(QUATERNION)), Quality(segments=segments))
        (solid,) = ev.solids
        assert solid.manifold.status().name == "NoError"
        errors.append(abs(solid.manifold.volume() - exact) / exact)
    assert errors[1] < errors[0] / 1.8                 # about first order in the grid step
    assert errors[1] < 0.06


def test_a_julia_fractal_takes_part_in_csg():
    body = ("  - difference:\n      - julia_fractal: {parameter: [-0.083, 0, -0.83, -0.025], "
            "max_iteration: 8}\n      - box: {corner1: [-3, 0, -3], corner2: [3, 3, 3]}\n")
    whole = trimesh.load(io.BytesIO(gencompile.compile(doc(QUATERNION), "stl",
                                                       options={"quality": Quality(segments=32)})),
                         file_type="stl")
    half = trimesh.load(io.BytesIO(gencompile.compile(doc(body), "stl",
                                                      options={"quality": Quality(segments=32)})),
                        file_type="stl")
    assert half.bounds[1][2] <= 1e-6 and whole.bounds[1][2] > 0.5   # the box took z > 0
    assert 0.3 * whole.volume < half.volume < 0.7 * whole.volume


@pytest.mark.parametrize("body, message, where", [
    ("  - julia_fractal: {parameter: [0, 0, 0, 0], function: reciprocal}\n",
     "a quaternion julia_fractal iterates sqr or cube, not reciprocal (hypercomplex takes "
     "reciprocal too)", "j.yaml:3:56"),
    ("  - julia_fractal: {parameter: [0, 0, 0, 0], max_iteration: 2.5}\n",
     "max_iteration is a whole number from 1 to 1000", "j.yaml:3:61"),
    ("  - julia_fractal: {parameter: [0, 0, 0, 0], slice: [1, 0, 0, 0]}\n",
     "the slice vector's fourth (w) component must not be zero", "j.yaml:3:53"),
    ("  - julia_fractal: {parameter: [0, 0, 0]}\n", "expected 4 items in parameter, found 3",
     "j.yaml:3:32"),
])
def test_julia_errors_at_their_line(body, message, where):
    with pytest.raises(GenCompileError) as e:
        gencompile.compile(doc(body))
    assert e.value.message == message
    assert f"{e.value.span.file}:{e.value.span.line}:{e.value.span.column}" == where
