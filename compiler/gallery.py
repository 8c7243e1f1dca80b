"""The batch gallery: DIR/index.html, a contact sheet that works opened from disk.

It shows every scene whose outputs the folder's cache records (so batches run one after
the other on one folder add up), with this run's failures and comparisons. Every name
is escaped as HTML text and every link percent-encoded as a relative URL: a scene file
named `javascript:....yaml`, or with `#`, `?` or `%` in its name, is a plain link.
"""
from __future__ import annotations

import os

from .batch_cache import state_dir
from .output import write_atomic
from .text import html_text, url_path

_PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>gencompile gallery</title>
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src 'self' file:; style-src 'unsafe-inline'; script-src 'sha256-{script_hash}'">
<style>
body {{ font-family: sans-serif; margin: 1.5em; background: #f4f4f4; }}
.grid {{ display: grid; grid-template-columns: repeat(auto-fill, minmax(240px, 1fr)); gap: 1em; }}
.card {{ background: white; padding: .6em; border-radius: 6px; box-shadow: 0 1px 3px #0002; }}
.card img {{ width: 100%; height: auto; display: block; background: #222; }}
.card h2 {{ font-size: 1em; margin: .4em 0 .2em; overflow-wrap: anywhere; }}
.meta, .links {{ font-size: .85em; color: #555; }}
.failed {{ color: #b00; }} .changed {{ color: #c60; font-weight: bold; }}
</style></head>
<body>
<h1>gencompile gallery</h1>
<p class="meta">{count} scenes</p>
<div class="grid">
{cards}
</div>
<script>{script}</script>
</body></html>
"""

# Marks the page once every image has loaded (or failed), for checks in a browser.
_SCRIPT = """
window.addEventListener("load", () => {
  const imgs = [...document.images];
  const ok = imgs.filter(i => i.complete && i.naturalWidth > 0).length;
  document.body.dataset.images = ok + "/" + imgs.length;
});
"""


class _Card:
    def __init__(self, name):
        self.name = name
        self.outputs: dict = {}     # target -> (relative output, seconds)
        self.notes: list = []


def write_gallery(out_dir: str, results, records=()) -> str:
    """Write out_dir/index.html for batch results and the folder's cache records."""
    import base64
    import hashlib

    cards: dict = {}
    for rec in records:
        name, target = rec.get("name"), rec.get("target")
        if isinstance(name, str) and isinstance(target, str):
            card = cards.setdefault(name, _Card(name))
            card.outputs[target] = (rec["output"], float(rec.get("seconds", 0) or 0))
    for r in results:
        card = cards.setdefault(r.name, _Card(r.name))
        if r.status == "failed":
            card.outputs.pop(r.target, None)
            card.notes.append(f'<span class="failed">{html_text(r.target)} failed</span>')
        else:
            card.outputs[r.target] = (os.path.relpath(r.output, out_dir), r.seconds)
        if r.changed:
            diff = url_path(os.path.relpath(os.path.join(state_dir(out_dir), "diffs",
                                                         r.name + ".png"), out_dir))
            card.notes.append(f'<a class="changed" href="{diff}">changed (psnr '
                              f'{r.psnr:.1f} dB)</a>')
    html_cards = [_card_html(out_dir, cards[name]) for name in sorted(cards)]
    path = os.path.join(out_dir, "index.html")
    script_hash = base64.b64encode(hashlib.sha256(_SCRIPT.encode()).digest()).decode()
    write_atomic(path, _PAGE.format(count=len(cards), cards="\n".join(html_cards),
                                    script=_SCRIPT, script_hash=script_hash))
    return path


def _card_html(out_dir: str, card: _Card) -> str:
    img = ""
    png = card.outputs.get("png")
    thumb = None
    if png and os.path.isfile(os.path.join(out_dir, png[0])):
        try:
            thumb = _thumbnail(out_dir, png[0])
        except (OSError, ValueError):     # the file is no longer a readable PNG
            thumb = None
    if thumb:
        img = (f'<a href="{url_path(png[0])}"><img src="{url_path(thumb)}" '
               f'alt="{html_text(card.name)}"></a>')
    links = " ".join(f'<a href="{url_path(rel)}">{html_text(t)}</a>'
                     for t, (rel, _) in card.outputs.items())
    seconds = png[1] if png else sum(s for _, s in card.outputs.values())
    return (f'<div class="card">{img}<h2>{html_text(card.name)}</h2>'
            f'<div class="meta">render {seconds:.2f} s {" ".join(card.notes)}</div>'
            f'<div class="links">{links}</div></div>')


def _thumbnail(out_dir: str, png_rel: str, size=(240, 180)) -> str:
    """A small copy of a render (made again only when older), relative to out_dir."""
    import io

    from PIL import Image

    rel = os.path.join(os.path.relpath(state_dir(out_dir), out_dir), "thumbs", png_rel)
    thumb, png = os.path.join(out_dir, rel), os.path.join(out_dir, png_rel)
    if not os.path.exists(thumb) or os.path.getmtime(thumb) < os.path.getmtime(png):
        buf = io.BytesIO()
        with Image.open(png) as im:
            im.thumbnail(size)
            im.save(buf, format="PNG")
        write_atomic(thumb, buf.getvalue())
    return rel
