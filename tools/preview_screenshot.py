"""Take the README's screenshot of `gencompile preview` (docs/images/preview.png):
examples/lissajous.yaml with fx=5 set from the page, in headless Chromium.

    .venv/bin/python tools/preview_screenshot.py
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main() -> int:
    tmp = tempfile.mkdtemp(prefix="gencompile-screenshot-")
    scene = os.path.join(tmp, "lissajous.yaml")
    shutil.copyfile(os.path.join(ROOT, "examples", "lissajous.yaml"), scene)
    proc = subprocess.Popen([sys.executable, "-m", "gencompile.cli", "preview", "lissajous.yaml",
                             "--port", "0"], cwd=tmp, stderr=subprocess.PIPE, text=True)
    try:
        url = re.search(r"(http://\S+/)", proc.stderr.readline()).group(1)
        out = os.path.join(ROOT, "docs", "images", "preview.png")
        spec = os.path.join(tmp, "steps.json")
        with open(spec, "w") as f:
            json.dump({"scene": scene, "downloads": tmp, "steps": [
                {"slider": "fx", "value": 5, "until": "render", "timeout": 120000},
                {"screenshot": out}]}, f)
        r = subprocess.run(["node", os.path.join(ROOT, "tools", "drive-preview.mjs"), url, spec],
                           cwd=ROOT, capture_output=True, text=True)
        if r.returncode:
            print(r.stderr, file=sys.stderr)
            return 1
        print(f"wrote {os.path.relpath(out, ROOT)}")
        return 0
    finally:
        proc.terminate()
        proc.wait(10)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
