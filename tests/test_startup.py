"""Start-up: a compile imports only what its target needs (no timing here: bench/frontend.py
times it). Each check runs a fresh interpreter and reads its sys.modules after the run."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT

FIG03 = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")

# Imported only by scenes, targets or errors that use them.
NOT_FOR_A_SPHERE = ("trimesh", "manifold3d", "fontTools", "PIL", "jsonschema", "difflib",
                    "traceback", "logging", "importlib.resources", "gencompile.fonts",
                    "gencompile.heightfields", "gencompile.mesh")


def modules_after(code: str, cwd) -> set:
    """The names in sys.modules after `code` runs in a fresh interpreter."""
    r = subprocess.run([sys.executable, "-c", code + "\nimport json, sys\n"
                        "print(json.dumps(sorted(sys.modules)))"],
                       capture_output=True, text=True, cwd=cwd)
    assert r.returncode == 0, r.stderr
    return set(json.loads(r.stdout.splitlines()[-1]))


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
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split("\n")[0] == "['CSG', 'Sphere']"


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
