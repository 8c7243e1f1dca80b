#!/usr/bin/env python3
"""Draw the peer-scene corpus sample and inventory the features each scene needs.

    python tools/corpus_sample.py                 # the sample and its inventory, as Markdown
    python tools/corpus_sample.py --json FILE     # the same as JSON
    python tools/corpus_sample.py --all           # the scan over every candidate (no sample)

Candidates are the scenes of two installed Debian packages: `povray-examples` (the .pov
files under /usr/share/povray-3.7/scenes, less files only ever #included by another and
scenes that read a data file the package does not ship) and `openscad` (the .scad files
under /usr/share/openscad/examples, less those importing an unshipped file). The sample
is stratified by category (the top folder): each package's 25 places are shared among its
categories in proportion to their candidates (largest remainder), and each category's
scenes are drawn from its sorted list with random.Random("SEED/package/category"), so a
given seed and package version always give the same 50 files. A scene counts as reading
unshipped data only when POV-Ray, rendering it as shipped, cannot open the file.

The inventory is a keyword scan (comments stripped; a scene's own local .inc files
scanned with it; identifiers from POV-Ray's standard includes looked up in those files),
with REVIEW: corrections made by reading each sampled scene, so that the table printed is
the checked one. Each feature is expressible today (None) or belongs to issue 11
(geometry) or 12 (appearance, camera and language), or to neither ("none").
"""
from __future__ import annotations

import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field

SEED = 2011                                      # the thesis' year
PER_PACKAGE = 25
POVRAY_SCENES = "/usr/share/povray-3.7/scenes"
POVRAY_INCLUDE = "/usr/share/povray-3.7/include"
OPENSCAD_EXAMPLES = "/usr/share/openscad/examples"
DATA_EXT = r"png|tga|gif|jpe?g|ppm|pgm|iff|tiff?|exr|hdr|df3|ttf|ttc|otf|dat|txt|csv|pot|bmp"

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from corpus_features import OPENSCAD_FEATURES, POVRAY_FEATURES, REVIEW, library_status  # noqa: E402


# ----------------------------------------------------------------------------- candidates

def strip_pov_comments(text: str) -> str:
    """POV-Ray SDL without // and /* */ comments (string literals kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            out.append(" ")
        elif text[i] == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


strip_scad_comments = strip_pov_comments          # OpenSCAD uses the same comment syntax


def read(path: str) -> str:
    with open(path, encoding="latin-1") as f:
        return f.read()


def local_includes(path: str, text: str, pattern: str, seen=None) -> list:
    """The local files (beside the scene) that `path` includes, recursively."""
    seen = set() if seen is None else seen
    found = []
    for name in re.findall(pattern, text):
        inc = os.path.join(os.path.dirname(path), name)
        if os.path.isfile(inc) and inc not in seen:
            seen.add(inc)
            found.append(inc)
            found += local_includes(inc, strip_pov_comments(read(inc)), pattern, seen)
    return found


POV_INCLUDE_RE = r'#include\s+"([^"]+)"'


def missing_data(path: str, text: str) -> list:
    """Data files the scene reads that neither its folder nor the include folder has
    (files the scene writes itself with #fopen ... write are not missing)."""
    written = set(re.findall(r'#fopen\s+\w+\s+"([^"]+)"\s+(?:write|append)', text))
    refs = re.findall(r'"([^"]+\.(?:%s))"' % DATA_EXT, text, re.I)
    folder = os.path.dirname(path)
    return sorted({r for r in refs if r not in written
                   and not os.path.exists(os.path.join(folder, r))
                   and not os.path.exists(os.path.join(POVRAY_INCLUDE, r))})


def povray_cannot_open(path: str) -> bool:
    """Whether POV-Ray, rendering the scene as shipped (a 16x12 draft), stops because a
    file cannot be opened. Many references sit in branches the default settings skip."""
    with tempfile.TemporaryDirectory() as tmp:
        r = subprocess.run(["povray", f"+I{os.path.basename(path)}", f"+O{tmp}/x.png",
                            "+W16", "+H12", "-D", "+WT1", "-GA", "+GF"],
                           cwd=os.path.dirname(path), capture_output=True, text=True,
                           timeout=600)
    return r.returncode != 0 and "Cannot open file" in r.stderr + r.stdout


def povray_candidates(root: str = POVRAY_SCENES):
    """(candidates, excluded): candidates as (relative path, category); excluded with why."""
    files = sorted(os.path.relpath(os.path.join(d, f), root)
                   for d, _, fs in os.walk(root) for f in fs if f.endswith((".pov", ".inc")))
    included = set()
    for rel in files:
        text = strip_pov_comments(read(os.path.join(root, rel)))
        for name in re.findall(POV_INCLUDE_RE, text):
            included.add(os.path.normpath(os.path.join(os.path.dirname(rel), name)))
    cands, excluded = [], []
    for rel in files:
        if not rel.endswith(".pov"):
            continue
        path = os.path.join(root, rel)
        text = strip_pov_comments(read(path))
        for inc in local_includes(path, text, POV_INCLUDE_RE):
            text += "\n" + strip_pov_comments(read(inc))
        if rel in included:
            excluded.append((rel, "only #included by another scene"))
        elif missing_data(path, text) and povray_cannot_open(path):
            excluded.append((rel, "POV-Ray cannot open " + ", ".join(missing_data(path, text))
                             + " (not shipped)"))
        else:
            cands.append((rel, rel.split(os.sep)[0]))
    return cands, excluded


def openscad_candidates(root: str = OPENSCAD_EXAMPLES):
    files = sorted(os.path.relpath(os.path.join(d, f), root)
                   for d, _, fs in os.walk(root) for f in fs if f.endswith(".scad"))
    cands, excluded = [], []
    for rel in files:
        text = strip_scad_comments(read(os.path.join(root, rel)))
        refs = re.findall(r'(?:import|surface)\s*\(\s*(?:file\s*=\s*)?"([^"]+)"', text)
        gone = [r for r in refs if not os.path.exists(os.path.join(root, os.path.dirname(rel), r))]
        if gone:
            excluded.append((rel, "reads unshipped " + ", ".join(gone)))
        else:
            cands.append((rel, rel.split(os.sep)[0]))
    return cands, excluded


# ----------------------------------------------------------------------------- the sample

def allocate(sizes: dict, total: int) -> dict:
    """Share `total` places among categories in proportion to their sizes (largest
    remainder; ties by category name)."""
    whole = sum(sizes.values())
    quotas = {c: total * n / whole for c, n in sizes.items()}
    share = {c: int(q) for c, q in quotas.items()}
    rest = sorted(sizes, key=lambda c: (-(quotas[c] - share[c]), c))
    for c in rest[:total - sum(share.values())]:
        share[c] += 1
    return share


def stratified_sample(cands: list, total: int, seed: int, package: str) -> list:
    """Draw `total` (path, category) pairs, stratified by category; each category draws
    from its own random.Random("SEED/package/category"), so a change to one category's
    files leaves the others' draws as they were."""
    by_cat = {}
    for rel, cat in cands:
        by_cat.setdefault(cat, []).append(rel)
    share = allocate({c: len(v) for c, v in by_cat.items()}, total)
    picked = []
    for cat in sorted(by_cat):
        rng = random.Random(f"{seed}/{package}/{cat}")
        picked += [(rel, cat) for rel in sorted(rng.sample(sorted(by_cat[cat]), share[cat]))]
    return picked


def draw(seed: int = SEED):
    """The sample: {"povray": [(path, category)...], "openscad": [...]}."""
    return {"povray": stratified_sample(povray_candidates()[0], PER_PACKAGE, seed, "povray"),
            "openscad": stratified_sample(openscad_candidates()[0], PER_PACKAGE, seed,
                                          "openscad")}


# ----------------------------------------------------------------------------- the scan

@dataclass
class Inventory:
    path: str
    category: str
    features: dict = field(default_factory=dict)    # feature -> issue (None: expressible)
    includes: list = field(default_factory=list)
    notes: list = field(default_factory=list)

    @property
    def blockers(self) -> dict:
        return {f: i for f, i in self.features.items() if i is not None}


def blocks(text: str, keyword: str) -> list:
    """The bodies of every `keyword { ... }` block in `text` (braces matched)."""
    out = []
    for m in re.finditer(r"\b%s\s*\{" % keyword, text):
        depth, i = 1, m.end()
        while i < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        out.append(text[m.end():i - 1])
    return out


def scan_povray(rel: str, category: str, root: str = POVRAY_SCENES) -> Inventory:
    path = os.path.join(root, rel)
    text = strip_pov_comments(read(path))
    inv = Inventory(rel, category)
    for inc in local_includes(path, text, POV_INCLUDE_RE):
        inv.includes.append(os.path.relpath(inc, os.path.dirname(path)))
        text += "\n" + strip_pov_comments(read(inc))
    std = [n for n in re.findall(POV_INCLUDE_RE, text)
           if os.path.exists(os.path.join(POVRAY_INCLUDE, n))]
    inv.includes += sorted(set(std))
    bare = re.sub(r'"[^"]*"', '""', text)
    for feat in POVRAY_FEATURES:
        if feat.found(bare, blocks):
            inv.features[feat.name] = feat.issue
    for name, issue in library_status(bare, sorted(set(std)), POVRAY_INCLUDE).items():
        inv.features[name] = issue
    return review(inv, "povray")


def scan_openscad(rel: str, category: str, root: str = OPENSCAD_EXAMPLES) -> Inventory:
    text = strip_scad_comments(read(os.path.join(root, rel)))
    inv = Inventory(rel, category)
    bare = re.sub(r'"[^"]*"', '""', text)
    for feat in OPENSCAD_FEATURES:
        if feat.found(bare, blocks):
            inv.features[feat.name] = feat.issue
    return review(inv, "openscad")


def review(inv: Inventory, package: str) -> Inventory:
    """Apply the corrections made by reading the scene (REVIEW), and say so."""
    fix = REVIEW.get(f"{package}/{inv.path}")
    if fix is None:
        return inv
    for name in fix.get("drop", ()):
        if name not in inv.features:
            raise SystemExit(f"REVIEW of {inv.path} drops {name!r}, which the scan no longer finds")
        del inv.features[name]
    for name, issue in fix.get("add", {}).items():
        inv.features[name] = issue
    inv.notes.append(fix["note"])
    return inv


def inventory(sample: dict, reviewed: bool = True) -> dict:
    """The scan of every sampled scene; with `reviewed`, every scene must have been read
    (an entry in REVIEW) and REVIEW must name no scene outside the sample."""
    invs = {"povray": [scan_povray(r, c) for r, c in sample["povray"]],
            "openscad": [scan_openscad(r, c) for r, c in sample["openscad"]]}
    if reviewed:
        names = {f"{p}/{i.path}" for p, v in invs.items() for i in v}
        unread = sorted(names - set(REVIEW))
        stale = sorted(set(REVIEW) - names)
        if unread or stale:
            raise SystemExit(f"corpus_sample: REVIEW is out of date: not yet read {unread}, "
                             f"not in the sample {stale}")
    return invs


# ----------------------------------------------------------------------------- reports

def ranking(invs: list) -> list:
    """(feature, issue, number of scenes it blocks, scenes it alone blocks), most first."""
    count, alone, issue = {}, {}, {}
    for inv in invs:
        for f, i in inv.blockers.items():
            count[f] = count.get(f, 0) + 1
            issue[f] = i
            if len(inv.blockers) == 1:
                alone[f] = alone.get(f, 0) + 1
    return sorted(((f, issue[f], n, alone.get(f, 0)) for f, n in count.items()),
                  key=lambda r: (-r[2], -r[3], r[0]))


def item_plan(invs: list) -> list:
    """A build order over issue items: each step takes the item that makes the most scenes
    fully expressible (ties: the item blocking the most scenes, then its name).
    Returns (item, scenes blocked by it, newly expressible scenes, cumulative count)."""
    needs = [{i for i in inv.blockers.values()} for inv in invs]
    done = set()
    total = sum(1 for n in needs if not n)
    plan = []
    remaining = set().union(*needs)
    while remaining:
        def gain(item):
            return sum(1 for n in needs if n and item in n and n <= done | {item})
        def blocked(item):
            return sum(1 for n in needs if item in n)
        best = min(remaining, key=lambda i: (-gain(i), -blocked(i), i))
        g = gain(best)
        done.add(best)
        remaining.discard(best)
        total += g
        plan.append((best, blocked(best), g, total))
    return plan


def strata_markdown() -> str:
    """Candidates and places per category, for both packages."""
    lines = ["| package | category | candidates | sampled |", "|---|---|---|---|"]
    for pkg, cands in (("povray-examples", povray_candidates()[0]),
                       ("openscad", openscad_candidates()[0])):
        sizes = {}
        for _, cat in cands:
            sizes[cat] = sizes.get(cat, 0) + 1
        share = allocate(sizes, PER_PACKAGE)
        lines += [f"| {pkg} | {c} | {sizes[c]} | {share[c]} |" for c in sorted(sizes)]
        lines.append(f"| {pkg} | all | {len(cands)} | {PER_PACKAGE} |")
    return "\n".join(lines) + "\n"


def markdown(seed: int, invs: dict) -> str:
    lines = [f"Seed {seed}; {PER_PACKAGE} scenes from each package.", ""]
    everyone = invs["povray"] + invs["openscad"]
    for package, title in (("povray", "POV-Ray 3.7 sample scenes (povray-examples)"),
                           ("openscad", "OpenSCAD 2021.01 examples (openscad)")):
        lines += [f"### {title}", "", "| # | scene | category | blocking features (issue) | expressible today |",
                  "|---|---|---|---|---|"]
        for k, inv in enumerate(invs[package], 1):
            b = "; ".join(f"{f} ({i})" for f, i in sorted(inv.blockers.items())) or "—"
            lines.append(f"| {k} | `{inv.path}` | {inv.category} | {b} | "
                         f"{'**yes**' if not inv.blockers else 'no'} |")
        lines.append("")
    ok = [inv for inv in everyone if not inv.blockers]
    lines += [f"Fully expressible today: **{len(ok)} of {len(everyone)}** "
              f"({sum(1 for i in invs['povray'] if not i.blockers)} POV-Ray, "
              f"{sum(1 for i in invs['openscad'] if not i.blockers)} OpenSCAD).", "",
              "### Blocking features, by the number of sampled scenes they block", "",
              "| feature | issue | scenes blocked | of which it alone blocks |", "|---|---|---|---|"]
    lines += [f"| {f} | {i} | {n} | {a} |" for f, i, n, a in ranking(everyone)]
    near = [inv for inv in everyone if len({i for i in inv.blockers.values()}) == 1]
    lines += ["", "### Scenes one item away", "",
              "| scene | the one item | its features |", "|---|---|---|"]
    lines += [f"| `{inv.path}` | {next(iter(inv.blockers.values()))} | "
              f"{'; '.join(sorted(inv.blockers))} |" for inv in near]
    lines += ["", "### A build order over the issues' items", "",
              "Each step adds the item that makes the most sampled scenes fully expressible "
              "(ties: the one blocking most scenes).", "",
              "| step | item | scenes it blocks | newly expressible | expressible after |",
              "|---|---|---|---|---|"]
    lines += [f"| {k} | {item} | {b} | {g} | {t} |"
              for k, (item, b, g, t) in enumerate(item_plan(everyone), 1)]
    return "\n".join(lines) + "\n"


def excluded_markdown() -> str:
    lines = ["| package | file | why it is not a candidate |", "|---|---|---|"]
    for pkg, (cands, excl) in (("povray-examples", povray_candidates()),
                               ("openscad", openscad_candidates())):
        lines += [f"| {pkg} | `{rel}` | {why} |" for rel, why in excl]
    return "\n".join(lines) + "\n"


def as_json(seed: int, invs: dict) -> dict:
    return {"seed": seed, "scenes": {p: [{"path": i.path, "category": i.category,
                                          "features": i.features, "includes": i.includes,
                                          "notes": i.notes} for i in v]
                                     for p, v in invs.items()}}


def update_readme(path: str, seed: int, invs: dict) -> None:
    """Replace each `<!-- corpus_sample: NAME -->` ... `<!-- /corpus_sample -->` block of
    the README with the generated text NAME (strata, excluded, inventory)."""
    parts = {"strata": strata_markdown, "excluded": excluded_markdown,
             "inventory": lambda: markdown(seed, invs)}
    with open(path, encoding="utf-8") as f:
        text = f.read()

    def fill(m):
        return f"{m.group(1)}\n{parts[m.group(2)]()}{m.group(3)}"
    new = re.sub(r"(<!-- corpus_sample: (\w+) -->)\n.*?(<!-- /corpus_sample -->)", fill, text,
                 flags=re.S)
    with open(path, "w", encoding="utf-8") as f:
        f.write(new)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=SEED)
    ap.add_argument("--json", metavar="FILE", help="write the inventory as JSON")
    ap.add_argument("--all", action="store_true", help="scan every candidate, print counts")
    ap.add_argument("--update-readme", metavar="README",
                    help="rewrite the generated parts of README (between its markers)")
    ap.add_argument("--unreviewed", action="store_true",
                    help="print the scan even where REVIEW does not match the sample")
    ap.add_argument("--excluded", action="store_true", help="list the files that are no "
                    "candidates, and why")
    args = ap.parse_args(argv)
    for root, pkg in ((POVRAY_SCENES, "povray-examples"), (OPENSCAD_EXAMPLES, "openscad")):
        if not os.path.isdir(root):
            sys.exit(f"corpus_sample: {root} is missing (apt-get install {pkg})")
    if args.excluded:
        sys.stdout.write(excluded_markdown())
        return 0
    if args.all:
        cands = povray_candidates()[0]
        invs = [scan_povray(r, c) for r, c in cands]
        print(f"{len(invs)} POV-Ray candidates, {sum(not i.blockers for i in invs)} expressible")
        for f, i, n, a in ranking(invs):
            print(f"{n:4d} {100 * n / len(invs):5.1f}%  {f} ({i})")
        return 0
    invs = inventory(draw(args.seed), reviewed=not args.unreviewed)
    if args.update_readme:
        update_readme(args.update_readme, args.seed, invs)
        return 0
    if args.json:
        with open(args.json, "w") as f:
            json.dump(as_json(args.seed, invs), f, indent=1, sort_keys=True)
    else:
        sys.stdout.write(markdown(args.seed, invs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
