"""The allocator setting for big scenes: freed big blocks are reused, not faulted in again
(counted in page faults, not timed)."""
import sys

import pytest

from conftest import run_python

FAULTS = """
import resource, sys
sys.path.insert(0, {root!r})
if {keep}:
    from gencompile.allocator import keep_freed_memory
    assert keep_freed_memory()
block = b"x" * (64 << 20)          # written whole: every page touched
del block
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
block = b"y" * (64 << 20)
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""
PAGES = (64 << 20) // 4096


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")
@pytest.mark.parametrize("keep", [False, True])
def test_a_freed_big_block_is_reused(keep, tmp_path):
    import gencompile
    root = gencompile.__path__[0].rsplit("/", 1)[0]
    faults = int(run_python(FAULTS.format(root=root, keep=keep), tmp_path))
    if keep:
        assert faults < PAGES // 10           # the heap's pages, already there
    else:
        assert faults > PAGES // 2            # glibc's default: a fresh mmap each time


def test_the_command_line_asks_for_it_on_a_big_file_only(tmp_path, monkeypatch):
    from gencompile import allocator
    calls = []
    monkeypatch.setattr(allocator, "keep_freed_memory", lambda: calls.append(1))
    small = tmp_path / "small.yaml"
    small.write_text("objects: []\n")
    allocator.tune_for(str(small))
    allocator.tune_for(str(tmp_path / "missing.yaml"))
    allocator.tune_for("-")
    assert calls == []
    big = tmp_path / "big.yaml"
    big.write_text("objects:\n" + "  - sphere: {radius: 1}\n" * (allocator.BIG_INPUT_BYTES // 24 + 1))
    from gencompile.cli import run
    assert run([str(small), "-o", str(tmp_path / "small.pov")]) == 0
    assert calls == []
    assert run([str(big), "-o", str(tmp_path / "big.pov"), "--max-values", "10000000"]) == 0
    assert calls == [1]
