"""Preview benchmark (run by bench/run.py --only preview): from a save of the scene file
to the updated 3D view in the page (headless Chromium driving `gencompile preview`,
tools/drive-preview.mjs), for fig04 (goal < 1 s) and fig18 at preview tessellation
(goal < 2 s), against a by-hand `gencompile SCENE -t glb` of the same scene, which is
only the compile, measured in the same run.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

from run import GENCOMPILE, ROOT, run_measured

DRIVER = os.path.join(ROOT, "tools", "drive-preview.mjs")
GOALS = {"fig04": 1.0, "fig18": 2.0}


def save_to_view(scene: str, tmp: str, saves: int) -> tuple[list[float], list[float]]:
    """Seconds from each of `saves` saves to the new 3D view, and to its draft render."""
    text = open(scene, encoding="utf-8").read()
    proc = subprocess.Popen([GENCOMPILE, "preview", scene, "--port", "0"],
                            stderr=subprocess.PIPE, text=True)
    try:
        url = re.search(r"(http://\S+/)", proc.stderr.readline()).group(1)
        spec = os.path.join(tmp, "steps.json")
        steps = [{"write": text + f"\n# save {i}\n", "until": "draft"} for i in range(saves)]
        with open(spec, "w") as f:
            json.dump({"scene": scene, "downloads": tmp, "initial": "view", "steps": steps}, f)
        r = subprocess.run(["node", DRIVER, url, spec], capture_output=True, text=True,
                           timeout=600, cwd=ROOT)
        if r.returncode != 0:
            sys.exit(f"the browser run failed:\n{r.stderr[-2000:]}")
        results = json.loads(r.stdout)["results"][1:]
        return [x["viewMs"] / 1000 for x in results], [x["ms"] / 1000 for x in results]
    finally:
        proc.terminate()
        proc.wait(10)


def main(saves: int = 5) -> None:
    if not (shutil.which("node") and shutil.which("chromium")):
        print("5. preview: skipped (needs node, playwright-core and Chromium: make test-tools)")
        return
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-preview-")
    print(f"5. preview: save -> updated 3D view in headless Chromium (median of {saves} saves;"
          " best in brackets)")
    for fig, goal in GOALS.items():
        scene = os.path.join(tmp, fig + ".yaml")
        shutil.copyfile(os.path.join(ROOT, "examples", "thesis", fig + ".yaml"), scene)
        view, draft = save_to_view(scene, tmp, saves)
        glb = min(run_measured([GENCOMPILE, scene, "-t", "glb", "--fa", "24", "-o",
                                os.path.join(tmp, fig + ".glb")])[0] for _ in range(3))
        met = "met" if statistics.median(view) < goal else "NOT MET"
        print(f"   {fig}: save -> 3D view {statistics.median(view):5.2f} s "
              f"({min(view):.2f}) | -> draft render {statistics.median(draft):5.2f} s | "
              f"by-hand glb compile {glb:5.2f} s | view/by-hand "
              f"{statistics.median(view) / glb:4.2f} | goal < {goal:.0f} s: {met}")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
