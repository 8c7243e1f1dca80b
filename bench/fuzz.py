#!/usr/bin/env python3
"""A longer fuzzing run than the test suite's: the expression parser, the loader and
random valid scenes, with many more examples and random seeds.

    .venv/bin/python bench/fuzz.py [--examples 20000] [--scenes 300]

A failure prints hypothesis' minimal example; keep it as a case in tests/bad/ (or in
tests/test_properties.py) when fixing it.
"""
import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests"))

from hypothesis import HealthCheck, given, settings  # noqa: E402

import strategies as S  # noqa: E402
import test_properties as T  # noqa: E402


def compile_scene(scene) -> None:
    T.compile_all(S.scene_text(scene))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=20000)
    ap.add_argument("--scenes", type=int, default=300)
    a = ap.parse_args()
    many = settings(max_examples=a.examples, deadline=None, database=None,
                    suppress_health_check=list(HealthCheck))
    few = settings(max_examples=a.scenes, deadline=None, database=None,
                   suppress_health_check=list(HealthCheck))
    runs = [("expressions", many(given(S.expressions)(T.check_expression))),
            ("loader", many(given(S.yaml_bytes)(T.check_loader))),
            ("scenes", few(given(S.scenes)(compile_scene)))]
    for name, run in runs:
        print(f"fuzzing {name} ...", flush=True)
        run()
        print(f"  {name}: no crash")
    return 0


if __name__ == "__main__":
    os.chdir(ROOT)
    sys.exit(main())
