"""The printability report's part count: the same number manifold3d's decompose() gives,
found without building a Manifold per part."""
import manifold3d as m3d
import numpy as np
import pytest

import gencompile
from gencompile.mesh import print_solids
from gencompile.mesh import mesh_arrays
from gencompile.report import _components, count_parts


@pytest.fixture
def manifold_of(tmp_path):
    def of(text):
        path = tmp_path / "scene.yaml"
        path.write_text(text)
        (s,) = print_solids(gencompile.build(str(path))).solids
        return s.manifold
    return of


SCENES = {
    "text with counters and dots":     # B, 8, o one part each; i j ; ? ! two; % three
        "objects:\n  - text: {text: 'Bij% 8o; ?!', font: timrom.ttf, size: 2, depth: 0.5}\n",
    "disjoint boxes":
        "objects:\n  - repeat: {i: {from: 0, to: 6}}\n"
        "    box: {corner1: [2*i, 0, 0], corner2: [2*i + 1, 1, 1]}\n",
    "boxes touching at an edge":
        "objects:\n  - union:\n      - box: {corner1: 0, corner2: 1}\n"
        "      - box: {corner1: [1, 1, 0], corner2: [2, 2, 1]}\n",
    "nested shells with a ball in the cavity":
        "objects:\n  - union:\n      - difference:\n          - sphere: {radius: 3}\n"
        "          - sphere: {radius: 2}\n      - sphere: {radius: 1}\n",
    "torus": "objects:\n  - torus: {major: 2, minor: 0.5}\n",
}


@pytest.mark.parametrize("name", SCENES)
def test_count_parts_is_what_decompose_says(name, manifold_of):
    man = manifold_of(SCENES[name])
    expected = {"text with counters and dots": 16, "disjoint boxes": 7,
                "boxes touching at an edge": 2, "nested shells with a ball in the cavity": 3,
                "torus": 1}[name]
    assert len(man.decompose()) == expected
    assert count_parts(man) == expected
    assert count_parts(man, mesh_arrays(man)[1]) == expected    # the report's own triangles


def test_vertices_split_by_properties_count_once(manifold_of):
    man = manifold_of(SCENES["text with counters and dots"]).calculate_normals(0, 30)
    mesh = man.to_mesh()
    split = _components(len(mesh.vert_properties), np.asarray(mesh.tri_verts, dtype=np.int64))
    assert split > len(man.decompose())          # the normals' seams cut the raw mesh apart
    assert count_parts(man) == len(man.decompose())
    assert count_parts(man, mesh_arrays(man)[1]) == len(man.decompose())   # not taken as-is


def test_count_parts_of_many_random_unions():
    rng = np.random.default_rng(7)
    for _ in range(20):
        cubes = [m3d.Manifold.cube((1, 1, 1)).translate(tuple(rng.uniform(0, 4, 3)))
                 for _ in range(12)]
        man = m3d.Manifold.batch_boolean(cubes, m3d.OpType.Add)
        assert count_parts(man) == len(man.decompose())


def test_an_empty_solid_has_no_parts():
    assert count_parts(m3d.Manifold()) == len(m3d.Manifold().decompose()) == 0
    assert count_parts(m3d.Manifold(), np.zeros((0, 3), dtype=np.int64)) == 0
