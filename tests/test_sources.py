"""gencompile.sources: every file a scene reads, confined, bounded, listed for the cache."""
import hashlib
import os

import pytest

import gencompile
from gencompile.diagnostics import LoadError
from gencompile.limits import Limits
from gencompile.sources import Sources, current

SCENE = "objects:\n  - sphere: {radius: 1}\n"


@pytest.fixture
def tree(tmp_path):
    (tmp_path / "scenes" / "parts").mkdir(parents=True)
    (tmp_path / "scenes" / "a.yaml").write_text(SCENE)
    (tmp_path / "scenes" / "parts" / "b.yaml").write_text("define: {}\n")
    (tmp_path / "secret.yaml").write_text("objects: []\n")
    return tmp_path


def test_files_inside_the_scene_tree_are_read_once_and_listed(tree):
    src = Sources(str(tree / "scenes" / "a.yaml"))
    doc = src.scene()
    assert doc.sources is src and doc.data["objects"][0]["sphere"]["radius"] == 1
    part = src.document("parts/b.yaml")
    assert src.document("parts/../parts/b.yaml") is part      # one Document per file
    assert part.file == "parts/b.yaml"                         # diagnostics name their file
    deps = src.dependencies()
    assert [os.path.basename(p) for p, _ in deps] == ["a.yaml", "b.yaml"]
    assert deps[0][1] == hashlib.sha256(SCENE.encode()).hexdigest()


def test_paths_out_of_the_tree_are_refused(tree):
    src = Sources(str(tree / "scenes" / "a.yaml"))
    with pytest.raises(LoadError, match="outside the scene's folder"):
        src.read("../secret.yaml")
    os.symlink(tree / "secret.yaml", tree / "scenes" / "link.yaml")
    with pytest.raises(LoadError, match="outside the scene's folder"):
        src.document("link.yaml")
    with pytest.raises(LoadError, match="outside the scene's folder"):
        src.read(str(tree / "secret.yaml"))                   # an absolute path too
    assert [os.path.basename(p) for p, _ in src.dependencies()] == []


def test_the_size_limit_holds_for_every_file(tree):
    (tree / "scenes" / "big.bin").write_bytes(b"x" * 2000)
    src = Sources(str(tree / "scenes" / "a.yaml"), Limits(max_file_bytes=1000))
    with pytest.raises(LoadError, match="limited to 1000"):
        src.read("big.bin")
    assert src.read("big.bin", max_bytes=4096) == b"x" * 2000


def test_compile_reports_the_files_it_read(tree):
    result = gencompile.compile_result(str(tree / "scenes" / "a.yaml"))
    assert [os.path.basename(p) for p, _ in result.dependencies] == ["a.yaml"]


def test_a_cache_entry_is_current_only_while_its_files_are_unchanged(tree):
    part = tree / "scenes" / "parts" / "b.yaml"
    deps = [(str(part), hashlib.sha256(part.read_bytes()).hexdigest())]
    assert current(deps)
    part.write_text("define: {x: {sphere: {radius: 2}}}\n")
    assert not current(deps)
    part.unlink()
    assert not current(deps)


def test_dependencies_hash_the_bytes_the_compile_read_even_when_asked_later(tree):
    scene = tree / "scenes" / "a.yaml"
    read = scene.read_bytes()
    result = gencompile.compile_result(str(scene))
    scene.write_bytes(read + b"\n# edited after the compile\n")
    (path, digest), = result.dependencies
    assert digest == hashlib.sha256(read).hexdigest()
    assert not current(result.dependencies)      # the edit makes a cache entry stale
