"""Copy the three.js module files the preview page uses from node_modules/three into
compiler/preview_page/three/ (run after changing three's version in package.json).

The page is served by a pip-installed gencompile too, which has no node_modules, so the
files ship inside the package, unchanged, with three.js's MIT licence.
"""
import os
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE = os.path.join(ROOT, "node_modules", "three")
DEST = os.path.join(ROOT, "compiler", "preview_page", "three")
FILES = (
    "LICENSE",
    "build/three.module.js",
    "build/three.core.js",
    "examples/jsm/loaders/GLTFLoader.js",
    "examples/jsm/controls/OrbitControls.js",
    "examples/jsm/environments/RoomEnvironment.js",
    "examples/jsm/utils/BufferGeometryUtils.js",
    "examples/jsm/utils/SkeletonUtils.js",
)


def main() -> int:
    if not os.path.isdir(SOURCE):
        print("node_modules/three is missing: run `make test-tools` first", file=sys.stderr)
        return 2
    shutil.rmtree(DEST, ignore_errors=True)
    for rel in FILES:
        os.makedirs(os.path.dirname(os.path.join(DEST, rel)), exist_ok=True)
        shutil.copyfile(os.path.join(SOURCE, rel), os.path.join(DEST, rel))
    print(f"copied {len(FILES)} files of three.js into {os.path.relpath(DEST, ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
