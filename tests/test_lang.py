"""The language of issue 12: user functions, let, lists, repeat over lists, seeded rand,
imports across files, and the animation clock (render --frames)."""
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import gencompile
from gencompile import ir
from gencompile.diagnostics import GenCompileError
from gencompile.expand import expand
from gencompile.limits import Limits
from gencompile.schema import validate

from conftest import requires


def build(text, params=None, limits=Limits(), vectorise=True):
    doc = gencompile.load_string(text, "t.yaml")
    validate(doc)
    return expand(doc, params, limits, vectorise)


# ------------------------------------------------------------------ functions

FUNCS = """functions:
  f: {params: [x], value: 0.5*x + 1}
  g: {params: [x], value: "[5*x + 20, f(x)*f(x) - 50, 0]"}
  fact: {params: [n], value: "if(n <= 0, 1, n*fact(n - 1))"}
  hyp: {params: [a, b], let: {s: a*a + b*b}, value: sqrt(s)}
"""


def test_user_functions_give_numbers_and_vectors_and_recurse():
    s = build(FUNCS + "objects:\n  - sphere: {center: 'g(4)', radius: 'fact(4)/hyp(3, 4)'}\n")
    (o,) = s.objects
    assert o.center.tolist() == [40, 9 - 50, 0] and float(o.radius) == 24 / 5


def test_user_functions_run_over_a_whole_generator_at_once():
    # fact over a generator: each member stops at its own base case (a lazy if)
    s = build(FUNCS + "objects:\n  - repeat: {i: {from: 0, to: 6}}\n"
              "    sphere: {center: '[i, fact(i), f(i)]', radius: 0.1}\n")
    (inst,) = s.objects
    assert isinstance(inst, ir.InstanceSet) and inst.count == 7
    assert inst.template.center[:, 1].tolist() == [1, 1, 2, 6, 24, 120, 720]
    assert inst.template.center[:, 2].tolist() == [0.5 * i + 1 for i in range(7)]


def test_recursion_is_bounded_by_max_function_depth_and_deep_recursion_works():
    text = FUNCS + "objects:\n  - sphere: {radius: 'fact(N)/fact(N)'}\nparams: {N: 90}\n"
    assert float(build(text).objects[0].radius) == 1     # 90 levels: no Python RecursionError
    with pytest.raises(GenCompileError, match="deeper than 50 levels.*--max-function-depth"):
        build(text, limits=Limits(max_function_depth=50))
    out = subprocess.run([sys.executable, "-m", "gencompile.cli", "--help"], capture_output=True,
                         text=True)
    help_text = subprocess.run([sys.executable, "-m", "gencompile.cli", "compile", "--help"],
                               capture_output=True, text=True).stdout
    assert out.returncode == 0 and "--max-function-depth" in help_text


def test_function_errors_name_the_call_or_the_body():
    with pytest.raises(GenCompileError, match="f\\(\\) takes 1 argument, not 2") as e:
        build(FUNCS + "objects:\n  - sphere: {radius: '1 + f(1, 2)'}\n")
    assert (e.value.span.line, e.value.span.column) == (7, 27)
    with pytest.raises(GenCompileError, match="unknown function 'facts' \\(did you mean 'fact'"):
        build(FUNCS + "objects:\n  - sphere: {radius: 'facts(1)'}\n")
    with pytest.raises(GenCompileError, match="division by zero") as e:
        build("functions:\n  inv: {params: [v], value: 1/v}\n"
              "objects:\n  - sphere: {radius: 'inv(0)'}\n")
    assert (e.value.span.line, e.value.span.column) == (2, 30)     # in the function's body


def test_let_in_templates_and_objects_sees_arguments_and_loop_variables():
    s = build("define:\n  c:\n    params: [side]\n    let: {l: side/3, h: l/2}\n"
              "    box: {corner1: -h, corner2: h}\n"
              "objects:\n  - c: {side: 6}\n"
              "  - repeat: {i: {from: 1, to: 3}}\n    let: {r: i/10}\n"
              "    sphere: {center: '[i, 0, 0]', radius: r}\n")
    box, spheres = s.objects
    assert box.corner2.tolist() == [1, 1, 1]
    assert spheres.template.radius.tolist() == [0.1, 0.2, 0.3]


# ------------------------------------------------------------------ lists

LISTS = """params:
  pts: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [0, 2, 1]]
  sizes: [0.1, 0.2, 0.3, 0.4]
  parts: [{at: [0, 1, 0], r: 0.5}, {at: [2, 1, 0], r: 0.25}]
  table: [[0, 0], [10, 1]]
"""


@pytest.mark.parametrize("vectorise", [True, False])
def test_lists_index_slice_len_sum_and_lookup(vectorise):
    s = build(LISTS + "objects:\n"
              "  - repeat: {i: {from: 0, to: 'len(pts) - 1'}}\n"
              "    sphere: {center: 'pts[i] + sum(pts[1:3])', radius: 'sizes[i]*lookup(5, table)'}\n",
              vectorise=vectorise)
    got = [(c, r) for o in s.objects for c, r in _spheres(o)]
    assert [c for c, _ in got] == [[3 + p[0], 1 + p[1], p[2]] for p in
                                  [[0, 0, 0], [1, 0, 0], [2, 1, 0], [0, 2, 1]]]
    assert [r for _, r in got] == pytest.approx([0.05, 0.1, 0.15, 0.2])


def _spheres(o):
    if isinstance(o, ir.InstanceSet):
        c = np.broadcast_to(o.template.center, (o.count, 3))
        r = np.broadcast_to(o.template.radius, (o.count,))
        return [(c[k].tolist(), float(r[k])) for k in range(o.count)]
    if isinstance(o, ir.CSG):
        return [x for ch in o.children for x in _spheres(ch)]
    return [(o.center.tolist(), float(o.radius))]


@pytest.mark.parametrize("vectorise", [True, False])
def test_repeat_runs_over_the_items_of_a_list(vectorise):
    s = build(LISTS + "objects:\n  - repeat: {p: pts}\n    sphere: {center: p, radius: 1}\n"
              "  - repeat: {q: parts}\n    sphere: {center: q.at, radius: q.r}\n"
              "  - repeat: {k: '[1, 2]', v: '[[0, 0, k], [k, 0, 0]]'}\n"
              "    sphere: {center: v, radius: k}\n", vectorise=vectorise)
    got = [x for o in s.objects for x in _spheres(o)]
    assert got == [([0, 0, 0], 1), ([1, 0, 0], 1), ([2, 1, 0], 1), ([0, 2, 1], 1),
                   ([0, 1, 0], 0.5), ([2, 1, 0], 0.25),
                   ([0, 0, 1], 1), ([1, 0, 0], 1), ([0, 0, 2], 2), ([2, 0, 0], 2)]
    if vectorise:   # the list loops stay instance sets: one pass over arrays
        assert all(isinstance(o, ir.InstanceSet) for o in s.objects)


def test_lists_as_template_arguments():
    s = build("define:\n  row:\n    params: [at]\n    union:\n      - repeat: {p: at}\n"
              "        sphere: {center: p, radius: '0.1*len(at)'}\n"
              "objects:\n  - row: {at: [[0, 0, 0], [1, 1, 1]]}\n")
    assert [r for o in s.objects for _, r in _spheres(o)] == pytest.approx([0.2, 0.2])


def test_rand_with_a_seed_is_deterministic_and_differs_by_seed():
    text = ("params: {seed: 7}\nobjects:\n  - repeat: {i: {from: 1, to: 50}}\n"
            "    sphere: {center: '[rand(i, seed), rand(i), 0]', radius: 0.1}\n")
    a, b = (build(text).objects[0].template.center for _ in range(2))
    c = build(text, {"seed": "8"}).objects[0].template.center
    assert np.array_equal(a, b) and not np.array_equal(a[:, 0], c[:, 0])
    assert np.array_equal(a[:, 1], c[:, 1]) and 0 <= a.min() and a.max() < 1
    # rand at scalar level (outside a generator) is one number, not a list of one
    assert gencompile.compile(gencompile.load_string(
        "objects:\n  - sphere: {radius: rand(3)}\n")).count("sphere {") == 1


# ------------------------------------------------------------------ imports

def _write(folder, files: dict):
    for name, text in files.items():
        path = os.path.join(folder, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)


def test_import_brings_definitions_materials_functions_and_params(tmp_path):
    _write(tmp_path, {
        "lib/parts.yaml": "import: [materials.yaml]\nparams: {r: 0.5}\n"
                          "functions:\n  twice: {params: [v], value: 2*v}\n"
                          "define:\n  ball: {params: [c], sphere: {center: c, radius: r}}\n",
        "lib/materials.yaml": "materials:\n  shiny: {pigment: Red}\n",
        "scene.yaml": "import: [lib/parts.yaml]\nobjects:\n"
                      "  - ball: {c: '[twice(1), 0, 0]'}\n    material: shiny\n"})
    scene = str(tmp_path / "scene.yaml")
    result = gencompile.compile_result(scene, "pov", {"r": "0.25"})
    assert "sphere { <2, 0, 0>, 0.25 pigment { color Red } }" in result.output
    read = [os.path.basename(p) for p, _ in result.dependencies]
    assert read == ["scene.yaml", "parts.yaml", "materials.yaml"]


def test_import_errors_name_the_file_they_are_in(tmp_path):
    _write(tmp_path, {"lib.yaml": "params: {r: 1}\nfunctions:\n  f: {params: [v], value: 'v +'}\n",
                      "scene.yaml": "import: [lib.yaml]\nobjects: []\n"})
    with pytest.raises(GenCompileError, match="ends too early") as e:
        gencompile.compile(str(tmp_path / "scene.yaml"))
    assert os.path.basename(e.value.span.file) == "lib.yaml" and e.value.span.line == 3
    _write(tmp_path, {"lib.yaml": "objects: []\n"})
    with pytest.raises(GenCompileError, match="unknown key 'objects'") as e:
        gencompile.compile(str(tmp_path / "scene.yaml"))
    assert os.path.basename(e.value.span.file) == "lib.yaml"


def test_import_cycles_are_reported_with_the_chain(tmp_path):
    _write(tmp_path, {"a.yaml": "import: [b.yaml]\n", "b.yaml": "import: [a.yaml]\n",
                      "scene.yaml": "import: [a.yaml]\nobjects: []\n"})
    with pytest.raises(GenCompileError, match="import cycle: scene.yaml -> a.yaml -> b.yaml -> a.yaml"):
        gencompile.compile(str(tmp_path / "scene.yaml"))


def test_imports_stay_in_the_scene_folder_or_an_include_path(tmp_path):
    _write(tmp_path, {"shared/lib.yaml": "params: {r: 3}\n",
                      "scenes/scene.yaml": "import: [lib.yaml]\nobjects:\n  - sphere: {radius: r}\n",
                      "scenes/up.yaml": "import: [../shared/lib.yaml]\nobjects: []\n"})
    scene = str(tmp_path / "scenes" / "scene.yaml")
    with pytest.raises(GenCompileError, match="no such file"):
        gencompile.compile(scene)
    with pytest.raises(GenCompileError, match="outside the scene's folder"):
        gencompile.compile(str(tmp_path / "scenes" / "up.yaml"))
    limits = Limits(include_paths=(str(tmp_path / "shared"),))
    assert "sphere { <0, 0, 0>, 3 }" in gencompile.compile(scene, limits=limits)
    r = subprocess.run([sys.executable, "-m", "gencompile.cli", scene, "-o", "-",
                        "--include-path", str(tmp_path / "shared")], capture_output=True, text=True)
    assert r.returncode == 0 and "sphere { <0, 0, 0>, 3 }" in r.stdout


# ------------------------------------------------------------------ the clock

CLOCKED = ("objects:\n  - sphere: {center: '[clock, frame_number, final_clock - initial_clock]',"
           " radius: 1}\n")


def test_clock_names_default_to_povrays_and_are_set_per_frame():
    (o,) = build(CLOCKED).objects
    assert o.center.tolist() == [0, 0, 1]
    from gencompile.animation import clock_values, frame_names, frame_params
    assert clock_values(5, 0, 2) == [(1, 0), (2, 0.5), (3, 1), (4, 1.5), (5, 2)]
    assert frame_names("out/a.png", 12)[:2] == ["out/a01.png", "out/a02.png"]
    (o,) = build(CLOCKED, frame_params({}, 3, 1.0, 0.0, 2.0)).objects
    assert o.center.tolist() == [1, 3, 2]


@requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
def test_render_frames_writes_numbered_frames_and_a_deterministic_animation(tmp_path):
    from PIL import Image
    scene = tmp_path / "anim.yaml"
    _write(tmp_path, {"lib/moves.yaml": "functions:\n  at: {params: [c], value: '[4*c - 2, 0, 0]'}\n"})
    scene.write_text("import: [moves.yaml]\n"         # found on the --include-path, in workers too
                     "camera: {location: [0, 0, -6], look_at: [0, 0, 0]}\nlights:\n"
                     "  - {location: [10, 10, -10]}\nobjects:\n"
                     "  - sphere: {center: 'at(clock)', radius: 0.8}\n"
                     "    material: Red\n")
    cmd = [sys.executable, "-m", "gencompile.cli", "render", str(scene), "--frames", "3",
           "--width", "40", "--height", "30", "--jobs", "2", "-o", str(tmp_path / "f.png"),
           "--include-path", str(tmp_path / "lib")]
    r = subprocess.run(cmd + ["--animation", str(tmp_path / "a.gif")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    frames = [np.asarray(Image.open(tmp_path / f"f{k}.png").convert("RGB")) for k in (1, 2, 3)]
    # the sphere moves left to right: its red mass shifts
    xs = [np.nonzero(f[..., 0].max(axis=0) > 100)[0].mean() for f in frames]
    assert xs[0] < xs[1] < xs[2]
    gif = Image.open(tmp_path / "a.gif")
    assert gif.n_frames == 3
    first = (tmp_path / "a.gif").read_bytes()
    r = subprocess.run(cmd + ["--animation", str(tmp_path / "b.gif")], capture_output=True, text=True)
    assert r.returncode == 0 and (tmp_path / "b.gif").read_bytes() == first
    bad = subprocess.run(cmd[:-2] + ["-o", "-"], capture_output=True, text=True)
    assert bad.returncode == 2 and "--frames writes many files" in bad.stderr


def test_a_literal_run_inside_an_imported_definition(tmp_path):
    body = "".join(f"      - sphere: {{radius: 1, center: [{i}, 0, 0]}}\n" for i in range(20))
    _write(tmp_path, {"lib.yaml": "define:\n  many:\n    union:\n" + body,
                      "scene.yaml": "import: [lib.yaml]\nobjects:\n  - many:\n"})
    sdl = gencompile.compile(str(tmp_path / "scene.yaml"))
    assert sdl.count("sphere {") == 20 and "sphere { <19, 0, 0>, 1 }" in sdl
