"""What is parsed from a file's content is kept for the next compile in the same process,
but only the few most recent contents: a preview that rebuilds on every save of a mesh
must not hold every saved version."""
import trimesh

import gencompile
from gencompile.content_cache import ContentCache
from gencompile.mesh import data


def test_the_cache_keeps_the_most_recently_used_entries():
    cache, made = ContentCache(size=2), []

    def make(k):
        made.append(k)
        return k * 10
    assert cache.get(1, lambda: make(1)) == 10
    assert cache.get(2, lambda: make(2)) == 20
    assert cache.get(1, lambda: make(1)) == 10     # kept, and now the most recent
    assert cache.get(3, lambda: make(3)) == 30     # 2 goes
    assert cache.get(1, lambda: make(1)) == 10
    assert cache.get(2, lambda: make(2)) == 20
    assert made == [1, 2, 3, 2] and len(cache) == 2


def test_a_failed_make_keeps_nothing():
    cache = ContentCache()

    def broken():
        raise ValueError("unreadable")
    try:
        cache.get("k", broken)
    except ValueError:
        pass
    assert len(cache) == 0 and cache.get("k", lambda: 1) == 1


def test_recompiling_after_each_save_of_a_mesh_keeps_a_bounded_number_of_versions(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text("camera: {location: [0, 2, -6], look_at: [0, 0, 0]}\n"
                     "objects:\n  - mesh: {file: part.stl}\n")
    for size in range(1, 13):                     # twelve saves, twelve contents
        trimesh.creation.box((size, size, size)).export(str(tmp_path / "part.stl"))
        result = gencompile.compile_result(str(scene), "stl")
        assert result.output
    assert len(data._IMPORTED) <= data._IMPORTED.size < 12
