"""Front-end benchmarks (run by bench/run.py --only frontend): scenes written out object
by object, as other programs export them, against POV-Ray's parse of the SDL
gencompile writes for them, in the same run.

1. 50,000 literal spheres, each with its own colour (`material: {pigment: [r, g, b]}`):
   compile, process start to SDL written (goal: <= 1.5x POV-Ray's parse of that SDL,
   peak memory < 300 MiB).
2. 1,000,000 literal spheres (a ~57 MB YAML file): compile (goal: < 10 s, < 2 GiB and
   <= 2x POV-Ray's parse of the SDL).
3. The first diagnostic of a 50,000-object file whose last object has an unknown key
   (goal: < 2 s).
4. Start-up: fig03 (one sphere), process start to SDL written (goal: <= 0.15 s), as a
   user who ran `pip install .` gets it: this repository installed, not editable, into
   a virtual environment made in the run (`installed_command`; its build fetches
   setuptools as `make setup` does). Beside it, the editable install of `make setup`
   with its bytecode cached (`cached_bytecode`; its finder costs each start some
   milliseconds) and, where PYTHONDONTWRITEBYTECODE is set, as it runs here, compiling
   every module of gencompile on every start.
5. Time to refusal of a file over `--max-values` (4,000,000 by default): a 22 MB file
   of literal spheres just over it, and a 40 MB one far over it (goal: < 0.5 s each;
   the loader's scan finds the value that crosses the limit without parsing).

The compiles run the real command line, as `pip install .` installs it (with the compiled
core of the literal path, compiler/compiled.py); the 50,000-sphere row is also given for
the editable install of `make setup`, whose finder costs each start some milliseconds. The 1,000,000-sphere file holds about ten
million values (keys, lists and numbers), more than the loader's default limit of
values written in a file (4,000,000), so its compile raises it with `--max-values`.

Each figure is given twice: wall-clock seconds (best of --repeat), and CPU seconds
(ours: user + system of the process; POV-Ray's: the "CPU-seconds" of its parse
statistic), which move less when other work shares the machine's two cores.
"""
from __future__ import annotations

import filecmp
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

from run import GENCOMPILE, ROOT

HEADER = """camera: {location: [50, 50, -150], look_at: [50, 50, 0]}
lights:
  - {location: [0, 400, -500], color: White}
objects:
"""


def write_coloured(path: str, n: int, bad_last: bool = False) -> None:
    """n spheres on a 100x100 grid of layers, each with its own colour."""
    with open(path, "w") as f:
        f.write(HEADER)
        for i in range(n):
            key = "centre" if bad_last and i == n - 1 else "center"
            f.write(f"  - sphere: {{radius: 0.4, {key}: [{i % 100}, {i // 100 % 100}, "
                    f"{i // 10000}]}}\n    material: {{pigment: [{i % 7 / 7:.3f}, "
                    f"{i % 11 / 11:.3f}, {i % 13 / 13:.3f}]}}\n")


def write_cloud(path: str, n: int) -> None:
    """n small spheres of a point cloud, three decimals per coordinate."""
    with open(path, "w") as f:
        f.write(HEADER)
        for i in range(n):
            x, y, z = (i * 7919 % 100003) / 1000, (i * 104729 % 100019) / 1000, i / (n / 100)
            f.write(f"  - sphere: {{radius: 0.05, center: [{x:.3f}, {y:.3f}, {z:.3f}]}}\n")


def cached_bytecode(tmp: str) -> dict:
    """The environment of a gencompile whose bytecode is cached, as an installed package's
    is (pip writes it at install time). With PYTHONDONTWRITEBYTECODE set (this machine
    sets it) an editable install compiles each of its modules on every start; here its
    bytecode is written once, under `tmp`, before anything is timed."""
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPYCACHEPREFIX"] = os.path.join(tmp, "pycache")
    subprocess.run([sys.executable, "-m", "compileall", "-q", os.path.join(ROOT, "compiler"),
                    os.path.join(ROOT, "backends"), os.path.join(ROOT, "schemas")],
                   env=env, check=True, stdout=subprocess.DEVNULL)
    return env


def installed_command(tmp: str) -> str:
    """The `gencompile` command of a non-editable install of this repository, as
    `pip install .` makes it: a virtual environment under `tmp` whose only package is
    gencompile (its bytecode written by pip at install time), its dependencies read from
    the running environment's site-packages (listed in a .pth file, which makes them
    importable without running that environment's own .pth files: no editable finder)."""
    import shutil
    import sysconfig

    venv, src = os.path.join(tmp, "installed"), os.path.join(tmp, "installed-src")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", venv], check=True)
    python = os.path.join(venv, "bin", "python")
    site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], capture_output=True, text=True, check=True)
    with open(os.path.join(site.stdout.strip(), "gencompile_bench_deps.pth"), "w") as f:
        f.write(sysconfig.get_paths()["purelib"] + "\n")
    # a copy of what the package is built from: an in-tree build would leave build/ here
    os.makedirs(src)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(os.path.join(ROOT, name), src)
    for name in ("compiler", "backends", "schemas"):
        shutil.copytree(os.path.join(ROOT, name), os.path.join(src, name),
                        ignore=shutil.ignore_patterns("__pycache__", "*.so"))
    r = subprocess.run([python, "-m", "pip", "install", "--quiet", "--no-deps", src],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"pip install . into {venv} failed:\n{r.stdout[-1500:]}{r.stderr[-1500:]}")
    return os.path.join(venv, "bin", "gencompile")


def measured(cmd, expect=0, cwd=ROOT, merge=False, env=None):
    """(wall s, peak RSS MiB, stderr, CPU s) of one child process, checking its exit code.

    With `merge`, the text returned is stdout and stderr together.
    """
    t0 = time.perf_counter()
    if merge:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             env=env)
        err = p.stdout.read()
    else:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             env=env)
        err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    code = os.waitstatus_to_exitcode(status)
    if code != expect:
        sys.exit(f"exit {code} (expected {expect}): {' '.join(cmd)}\n"
                 f"{err.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_maxrss / 1024, err.decode(errors="replace"), \
        usage.ru_utime + usage.ru_stime


def best(cmd, repeat, expect=0, env=None):
    """(best wall s, peak RSS MiB, stderr, best CPU s) over `repeat` runs; the median
    wall and CPU seconds are printed by `row`, kept in `best.medians`."""
    runs = [measured(cmd, expect, env=env) for _ in range(repeat)]
    best.medians = (sorted(r[0] for r in runs)[len(runs) // 2],
                    sorted(r[3] for r in runs)[len(runs) // 2])
    return (min(r[0] for r in runs), max(r[1] for r in runs), runs[0][2],
            min(r[3] for r in runs))


# The loader's text-level fast path for literal lists (gencompile.literal_text) switched
# off: the same compile through the YAML parser, for comparison in the same run.
PARSER_PATH = dict(os.environ, GENCOMPILE_SLOW_LOAD="1")


def povray_parse(scene, repeat):
    """POV-Ray's best parse time of `scene`: (wall seconds, CPU seconds), its own statistic."""
    walls, cpus = [], []
    for _ in range(repeat):
        _, _, log, _ = measured(["povray", f"+I{os.path.basename(scene)}", "-F", "-D", "+W8",
                                 "+H6", "-A", "+V"], cwd=os.path.dirname(scene), merge=True)
        m = re.search(r"Parse Time:.*\(\s*([\d.]+) seconds\)\s*\n\s*using \d+ thread\(s\) "
                      r"with\s*([\d.]+) CPU-seconds", log)
        if not m:
            sys.exit(f"no parse time in POV-Ray's output for {scene}")
        walls.append(float(m.group(1)))
        cpus.append(float(m.group(2)))
    return min(walls), min(cpus)


def compile_cmd(scene, out, *extra, command=GENCOMPILE):
    return [command, scene, "-o", out, "--max-file-bytes", str(2 ** 30), *extra]


def main(repeat: int = 3, big: int = 1_000_000) -> None:
    with tempfile.TemporaryDirectory(prefix="gencompile-bench-frontend-") as tmp:
        rows(tmp, repeat, big)     # its files (some 300 MB) go with it


def rows(tmp: str, repeat: int, big: int) -> None:
    """The rows of the front-end benchmark, their files written under `tmp`."""
    installed = installed_command(tmp)
    print("5. literal scenes (written out object by object) vs POV-Ray's parse of the SDL "
          "gencompile writes; wall s [CPU s]. The compiles run gencompile as `pip install .`\n"
          f"   installs it (with its compiled core): {installed}")

    def row(label, scene, reps, goal, *extra, editable=False):
        out = os.path.splitext(scene)[0] + ".pov"
        wall, rss, _, cpu = best(compile_cmd(scene, out, *extra, command=installed), reps)
        mwall, mcpu = best.medians
        pwall, pcpu = povray_parse(out, reps)
        print(f"   {label}: compile {wall:6.2f} s [{cpu:6.2f}] (median {mwall:.2f} [{mcpu:.2f}]), "
              f"{rss:5.0f} MiB | POV-Ray parse {pwall:5.2f} s [{pcpu:5.2f}] | ratio "
              f"{wall / pwall:5.2f} [{cpu / pcpu:5.2f}] ({goal})")
        if editable:
            ewall, _, _, ecpu = best(compile_cmd(scene, out, *extra), reps)
            print(f"     the same with the editable install of `make setup`: {ewall:6.2f} s "
                  f"[{ecpu:6.2f}], ratio {ewall / pwall:5.2f} [{ecpu / pcpu:5.2f}]")
        slow = os.path.splitext(scene)[0] + "_parser.pov"
        swall, srss, _, scpu = best(compile_cmd(scene, slow, *extra, command=installed), reps,
                                   env=PARSER_PATH)
        # compared a block at a time: a child's peak RSS (wait4's ru_maxrss) starts from
        # this process's, which reading two 60 MB files whole would raise for every later row
        same = filecmp.cmp(out, slow, shallow=False)
        print(f"     the same through the YAML parser (GENCOMPILE_SLOW_LOAD=1): {swall:6.2f} s "
              f"[{scpu:6.2f}], {srss:5.0f} MiB, {'the same' if same else 'DIFFERENT'} SDL")
        if not same:
            sys.exit(f"the fast path and the parser path wrote different SDL for {scene}")

    coloured = os.path.join(tmp, "coloured_50k.yaml")
    write_coloured(coloured, 50_000)
    row("50,000 spheres with own colours", coloured, repeat, "goal <= 1.5, < 300 MiB",
        editable=True)

    cloud = os.path.join(tmp, "cloud_1m.yaml")
    write_cloud(cloud, big)
    size = os.path.getsize(cloud) / 2 ** 20
    row(f"{big:,} spheres ({size:.0f} MiB of YAML)", cloud, 1,
        "goal < 10 s, < 2048 MiB, ratio <= 2", "--max-values", str(12 * big + 100))

    bad = os.path.join(tmp, "bad_last_50k.yaml")
    write_coloured(bad, 50_000, bad_last=True)
    wall, rss, err, cpu = best(compile_cmd(bad, os.path.join(tmp, "bad.pov"), command=installed),
                               repeat, expect=2)
    first = err.splitlines()[0] if err else "(nothing printed)"
    first = re.sub(r"^.*?bad_last_50k", "bad_last_50k", first)
    print(f"   50,000 objects, an unknown key in the last: first diagnostic after {wall:5.2f} s "
          f"[{cpu:5.2f}], {rss:4.0f} MiB (goal < 2 s)\n     {first}")

    start_up(tmp, max(3 * repeat, 9), installed)

    for n, label in ((236_000, "just over"), (430_000, "far over")):
        over = os.path.join(tmp, f"over_{n}.yaml")
        write_coloured(over, n)
        size = os.path.getsize(over) / 1e6
        wall, rss, err, cpu = best(compile_cmd(over, os.path.join(tmp, "over.pov"),
                                               command=installed), repeat, expect=2)
        if "values (raise the limit with --max-values)" not in err:
            sys.exit(f"not refused for its values: {err[-500:]}")
        where = err.splitlines()[0].split(": error")[0].rsplit("/", 1)[-1]
        print(f"   {size:.0f} MB file {label} the value limit: refused after {wall:5.2f} s "
              f"[{cpu:5.2f}], {rss:4.0f} MiB, at {where} (goal < 0.5 s)")


def start_up(tmp: str, repeat: int, installed: str) -> None:
    """fig03, process start to SDL written: min and median of `repeat` runs of each way,
    interleaved (the machine is shared: the minimum is the figure, the median its noise)."""
    fig03 = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
    out = ["-o", os.path.join(tmp, "fig03.pov")]
    ways = {"installed (pip install .)": ([installed, fig03, *out], None),
            "editable install, bytecode cached": ([GENCOMPILE, fig03, *out],
                                                  cached_bytecode(tmp))}
    if os.environ.get("PYTHONDONTWRITEBYTECODE"):
        ways["editable, compiling its modules on each start (PYTHONDONTWRITEBYTECODE)"] = \
            ([GENCOMPILE, fig03, *out], None)
    runs = {way: [] for way in ways}
    for cmd, env in ways.values():      # once each first: the file cache warm for all
        measured(cmd, env=env)
    for _ in range(repeat):
        for way, (cmd, env) in ways.items():
            runs[way].append(measured(cmd, env=env))
    for way, rs in runs.items():
        walls, cpus = [r[0] for r in rs], [r[3] for r in rs]
        goal = " (goal <= 0.15 s)" if way.startswith("installed") else ""
        print(f"   fig03 start-up, process start to SDL written, {way}: {min(walls):5.3f} s "
              f"[{min(cpus):5.3f}], median {statistics.median(walls):5.3f} s "
              f"[{statistics.median(cpus):5.3f}], {max(r[1] for r in rs):4.0f} MiB{goal}")


if __name__ == "__main__":
    main()
