"""Start-up: a compile imports only what its target needs (no timing here: bench/frontend.py
times it). Each check runs a fresh interpreter and reads its sys.modules after the run."""
import ast
import json
import os

import numpy as np
import pytest

from conftest import ROOT, run_python

FIG03 = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")

# Imported only by scenes, targets or errors that use them.
NOT_FOR_A_SPHERE = ("trimesh", "manifold3d", "fontTools", "PIL", "jsonschema", "difflib",
                    "traceback", "logging", "importlib.resources", "gencompile.fonts",
                    "gencompile.heightfields", "gencompile.mesh",
                    # argparse imports shutil (and bz2, lzma) for the terminal's width
                    "shutil", "bz2", "lzma",
                    # the files read are hashed only when the result's dependencies are asked
                    "hashlib",
                    # a small scene is validated in Python (compiler/schema_quick.py):
                    # jsonschema-rs, and the socket and email it imports, serve big scenes
                    # and the ones the quick check cannot decide (its urllib: the editable
                    # install's finder imports it too)
                    "jsonschema_rs", "socket", "email",
                    # OpenSCAD's str() of a number only; text with characters to escape
                    "decimal", "unicodedata")


def modules_after(code: str, cwd) -> set:
    """The names in sys.modules after `code` runs in a fresh interpreter."""
    out = run_python(code + "\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))", cwd)
    return set(json.loads(out.splitlines()[-1]))


def compiled_with_cli(args, cwd) -> set:
    return modules_after("from gencompile.cli import run\n"
                         f"assert run({args!r}) == 0", cwd)


def test_a_sphere_to_sdl_imports_no_mesh_font_or_error_libraries(tmp_path):
    loaded = compiled_with_cli([FIG03, "-o", "fig03.pov"], tmp_path)
    assert (tmp_path / "fig03.pov").stat().st_size > 0
    assert sorted(loaded & set(NOT_FOR_A_SPHERE)) == []


def test_a_sphere_makes_only_the_ir_classes_it_uses(tmp_path):
    """A kind's IR class (a dataclass: costly to make) is made at its first use."""
    code = ("from gencompile.cli import run\n"
            f"assert run([{FIG03!r}, '-o', 'fig03.pov']) == 0\n"
            "from gencompile import ir, kinds\n"
            "print(sorted(kinds.CLASSES))\n"
            "assert ir.Torus is kinds.get('torus').node and 'Torus' in kinds.CLASSES\n")
    assert run_python(code, tmp_path).split("\n")[0] == "['CSG', 'Sphere']"


def test_a_sphere_makes_only_the_ir_classes_it_uses_of_ir_py(tmp_path):
    """ir.py's own classes (materials, lights, fog, ...) are made dataclasses at their first
    use too: fig03 leaves fog, media, rainbows ... unmade, and they work when asked for."""
    code = ("from gencompile.cli import run\n"
            f"assert run([{FIG03!r}, '-o', 'fig03.pov']) == 0\n"
            "import dataclasses\n"
            "from gencompile import ir\n"
            "print(sorted(ir._declared.names()))\n"
            "from gencompile.ir import Fog\n"
            "assert dataclasses.is_dataclass(Fog) and Fog is ir.Fog\n"
            "f = dataclasses.replace(Fog(1.0, ir.Color([1, 1, 1])), ground=True)\n"
            "assert f.ground and 'Fog' not in ir._declared.names()\n")
    unmade = set(ast.literal_eval(run_python(code, tmp_path).split("\n")[0]))
    assert {"Fog", "Media", "Interior", "Rainbow", "SkySphere", "Normal", "Radiosity",
            "TriangleMesh"} <= unmade
    assert not unmade & {"Scene", "Camera", "Light", "Color", "Material"}   # fig03 uses them


def test_no_regex_of_gencompile_is_compiled_at_import(tmp_path):
    """The modules a compile to SDL imports compile their regexes at their first use."""
    code = ("import re, sys\n"
            "compiled = []\n"
            "_compile = re.compile\n"
            "def spy(pattern, flags=0):\n"
            "    where = sys._getframe(1).f_code.co_filename\n"
            "    if '/compiler/' in where or '/backends/' in where or '/gencompile/' in where:\n"
            "        compiled.append((where, pattern))\n"
            "    return _compile(pattern, flags)\n"
            "re.compile = spy\n"
            "import gencompile.cli, gencompile.expand, gencompile.loader, gencompile.schema\n"
            "import gencompile.backends.pov\n"
            "assert compiled == [], compiled\n")
    run_python(code, tmp_path)


def test_a_sphere_parses_only_the_library_sections_it_uses(tmp_path):
    """compiler/library_data.json holds one section to a line: fig03 (Red, White) parses
    the pigments it looks its colour up in, not the 372 textures."""
    code = ("from gencompile import library\n"
            "asked, section = [], library.section\n"
            "def spy(name):\n"
            "    asked.append(name)\n"
            "    return section(name)\n"
            "library.section = spy\n"
            "from gencompile.cli import run\n"
            f"assert run([{FIG03!r}, '-o', 'fig03.pov']) == 0\n"
            "print(library.data.cache_info().currsize, sorted(set(asked)))\n")
    whole, asked = run_python(code, tmp_path).split(" ", 1)
    assert whole == "0" and ast.literal_eval(asked) == ["pigments"]


def test_the_library_sections_are_the_whole_file():
    from gencompile import library

    whole = library.data()
    assert list(library._section_texts()) == list(whole)
    assert all(library.section(name) == value for name, value in whole.items())


@pytest.mark.parametrize("argv", [
    ["compile", "s.yaml", "-o", "s.pov", "--segments", "12", "--max-values", "9"],
    ["render", "s.yaml", "--width", "64", "--frames", "3", "--set", "a=1"],
    ["batch", "a", "b", "--out", "o", "--targets", "pov"],
    ["preview", "s.yaml", "--port", "0"],
    ["schema"], ["targets"]])
def test_the_parser_of_one_command_parses_as_the_whole_parser(argv):
    """The command line builds only the options of the command given (a parser of every
    command costs start-up time); what it parses is what the whole parser parses."""
    from gencompile.cli import _parser

    assert vars(_parser(argv[0]).parse_args(argv)) == vars(_parser().parse_args(argv))


def test_stl_is_written_without_trimesh(tmp_path):
    loaded = compiled_with_cli([FIG03, "-t", "stl", "-o", "fig03.stl"], tmp_path)
    assert (tmp_path / "fig03.stl").stat().st_size > 84
    assert "manifold3d" in loaded          # the mesh is made...
    assert "trimesh" not in loaded         # ... and written without trimesh
    assert "gencompile.display" not in loaded and "gencompile.pbr" not in loaded  # viewers'


def test_a_small_file_is_loaded_without_numpy(tmp_path):
    """numpy serves the value scan of files big enough to pass --max-values only."""
    loaded = modules_after("from gencompile.loader import load_text\n"
                           "load_text('objects:\\n  - sphere: {radius: 1}\\n')", tmp_path)
    assert "gencompile.value_scan" in loaded and "numpy" not in loaded


def _trimesh_stl(parts) -> bytes:
    import trimesh

    meshes = [trimesh.Trimesh(v, f, process=False) for v, f in parts]
    mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
    return trimesh.exchange.stl.export_stl(mesh)


@pytest.mark.parametrize("seed", range(6))
def test_binary_stl_has_trimesh_bytes(seed):
    """The STL writer gives the bytes trimesh's export_stl gave (the goldens' writer):
    random triangles at many scales, degenerate ones (a repeated corner, collinear
    corners, a cross product just under and over trimesh's zero) and several solids."""
    from gencompile.backends.stl import binary_stl

    rng = np.random.default_rng(seed)
    parts = []
    for _ in range(1 + seed % 3):
        v = rng.normal(size=(60, 3)) * 10.0 ** rng.integers(-4, 5)
        f = rng.integers(0, len(v), size=(80, 3))
        f[:5, 1] = f[:5, 0]                             # a repeated corner
        v[1] = (v[0] + v[2]) / 2
        f[5] = (0, 1, 2)                                # collinear
        v[3:6] = [[0, 0, 0], [1e-7, 0, 0], [0, 1e-6, 0]]  # |cross| 1e-13: trimesh's zero
        v[6:9] = [[0, 0, 0], [2e-7, 0, 0], [0, 1e-6, 0]]  # just over it
        f[6], f[7] = (3, 4, 5), (6, 7, 8)
        parts.append((v, f))
    triangles = np.concatenate([v[f] for v, f in parts])
    assert binary_stl(triangles) == _trimesh_stl(parts)


def test_stl_of_a_scene_has_trimesh_bytes():
    """A real solid (fig04's CSG part) through the STL target, against trimesh's writer
    fed the same printable arrays."""
    import gencompile
    from gencompile.backends import _meshio

    scene = gencompile.build(os.path.join(ROOT, "examples", "thesis", "fig04.yaml"))
    options = {"max_triangles": 10 ** 7}
    result = _meshio.result_of(None)
    parts = [_meshio.printable_arrays(s, options, result)
             for s in _meshio.solids(scene, options, result)]
    ours = gencompile.compile(os.path.join(ROOT, "examples", "thesis", "fig04.yaml"), "stl")
    assert ours == _trimesh_stl(parts)


@pytest.mark.parametrize("options", [{}, {"eq": False}, {"frozen": True}, {"repr": False}])
def test_a_class_made_at_first_use_behaves_as_its_dataclass(options):
    """gencompile.lazy_classes gives a declared class the dataclass it would be: the same
    fields and __init__, and (shared, not generated) __repr__, == and hashability."""
    import dataclasses

    from gencompile.lazy_classes import Declarations

    def declare():
        class Pair:
            a: object
            b: list = dataclasses.field(default_factory=list)
            c: float = dataclasses.field(default=0.0, repr=False, compare=False)
        return Pair

    namespace = {}
    declared = Declarations(namespace)
    namespace["Pair"] = declared(**options)(declare())
    declared.seal()
    assert "Pair" not in namespace and declared.names() == ["Pair"]
    ours, theirs = declared.make("Pair"), dataclasses.dataclass(**options)(declare())
    assert declared.make("Pair") is ours and namespace["Pair"] is ours
    assert declared.make("Other") is None

    def outcome(f):
        try:
            return f()
        except Exception as e:       # the same exception counts as the same behaviour
            return type(e).__name__

    for cls in (ours, theirs):
        cls.__qualname__ = "Pair"
    x, y = ours(1, [2], 3.0), theirs(1, [2], 3.0)
    y2 = theirs(1, [2], 4.0)
    shown = options.get("repr", True)
    assert repr(x) == repr(y) if shown else ours.__repr__ is theirs.__repr__ is object.__repr__
    assert (ours(1, [2], 4.0) == x) == (y2 == y) and (x == (1, [2])) == (y == (1, [2]))
    assert (ours(9) != x) == (theirs(9) != y)
    assert type(outcome(lambda: hash(ours(1)))) is type(outcome(lambda: hash(theirs(1))))
    assert (ours.__hash__ is None) == (theirs.__hash__ is None)
    assert outcome(lambda: setattr(x, "a", 2)) == outcome(lambda: setattr(y, "a", 2))
    x.b.append(x)
    y.b.append(y)
    assert repr(x) == repr(y) or not shown    # a cycle prints as [...] in both
    assert [f.name for f in dataclasses.fields(ours)] == ["a", "b", "c"]
    assert dataclasses.replace(x, a=5).a == 5


def test_the_command_runs_numpy_without_huge_pages_unless_the_user_asks(tmp_path):
    # numpy's default (madvise huge pages) makes each first touch of a big array wait for
    # the kernel's compaction under the usual defrag = madvise
    code = ("from gencompile import cli\ntry:\n"
            f"    cli.main([{FIG03!r}, '-o', 'f.pov'])\nexcept SystemExit:\n    pass\n"
            "import numpy\nprint(numpy._core.multiarray._get_madvise_hugepage())")
    env = {k: v for k, v in os.environ.items() if k != "NUMPY_MADVISE_HUGEPAGE"}

    def hugepages(env):
        return run_python(code, tmp_path, env).split()[-1]
    assert hugepages(env) == "False"
    assert hugepages({**env, "NUMPY_MADVISE_HUGEPAGE": "1"}) == "True"


def test_the_classes_every_compile_makes_share_their_generated_methods():
    """The dataclasses made at import (lazy_classes.record) compile only their __init__
    (and a frozen one's __setattr__): __repr__, __eq__ and __hash__ are shared, and give
    what the generated ones give (a frozen class hashes as the tuple of its fields)."""
    import dataclasses

    from gencompile import diagnostics, functions, kinds, lazy_classes, limits, loader, nodes
    from gencompile import patterns, result, sources
    from gencompile.expand import runs

    made = [diagnostics.Span, diagnostics.Warning_, limits.Limits, loader.Document,
            sources.SourceFile, result.Result, functions.Function, nodes.Node, kinds.Field,
            kinds.Kind, patterns.Arg, patterns.Pattern, runs.LiteralRun, kinds.get("torus").node]
    assert all(dataclasses.is_dataclass(c) and c.__repr__ is lazy_classes.shared_repr
               for c in made)
    span = diagnostics.Span("f.yaml", 3, 4, ("objects", 0))
    assert hash(span) == hash(("f.yaml", 3, 4, ("objects", 0)))
    assert span == diagnostics.Span("f.yaml", 3, 4, ("objects", 0)) != span.at_column(1)
    assert repr(span) == "Span(file='f.yaml', line=3, column=4, path=('objects', 0))"
    with pytest.raises(dataclasses.FrozenInstanceError):
        span.line = 5
    assert limits.Limits() == limits.Limits() and len({limits.Limits(), limits.Limits()}) == 1


def test_the_command_leaves_its_objects_to_the_operating_system_at_exit(tmp_path):
    """The command freezes the collector's objects before it exits (the shutdown's
    collection would free each one: ~25 ms of fig03); a library call does not."""
    code = ("import atexit, gc\n"
            "atexit.register(lambda: print('frozen', gc.get_freeze_count() > 0))\n"
            "from gencompile import cli\n"
            f"cli.run([{FIG03!r}, '-o', 'library.pov'])\n"
            "print('after run', gc.get_freeze_count() > 0)\n"
            f"cli.main([{FIG03!r}, '-o', 'f.pov'])\n")
    out = run_python(code, tmp_path).split("\n")
    assert "after run False" in out and "frozen True" in out
    assert (tmp_path / "f.pov").read_bytes() == (tmp_path / "library.pov").read_bytes()


def test_a_literal_list_is_validated_without_jsonschema_rs(tmp_path):
    """The skeletons of a long literal list (one here) go through the quick check too."""
    scene = tmp_path / "cloud.yaml"
    scene.write_text("objects:\n" + "".join(
        f"  - sphere: {{radius: 0.5, center: [{i}, 0, 0]}}\n"
        f"    material: {{pigment: [{i % 7 / 7:.3f}, 0.5, 0.25]}}\n" for i in range(200)))
    code = ("from gencompile.cli import run\n"
            f"assert run([{str(scene)!r}, '-o', 'cloud.pov']) == 0\n"
            "from gencompile import sources\n")
    loaded = modules_after(code, tmp_path)
    assert (tmp_path / "cloud.pov").read_text().count("sphere {") == 200
    assert "gencompile.literal_text" in loaded       # the fast path took the list
    assert "jsonschema_rs" not in loaded
