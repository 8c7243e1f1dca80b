"""The batch gallery: DIR/index.html, a contact sheet that works opened from disk."""
from __future__ import annotations

import html
import os

from .output import write_atomic

_PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>gencompile gallery</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; background: #f4f4f4; }}
.grid {{ display: grid; grid-template-columns: repeat(auto-fill, minmax(240px, 1fr)); gap: 1em; }}
.card {{ background: white; padding: .6em; border-radius: 6px; box-shadow: 0 1px 3px #0002; }}
.card img {{ width: 100%; height: auto; display: block; background: #222; }}
.card h2 {{ font-size: 1em; margin: .4em 0 .2em; }}
.meta, .links {{ font-size: .85em; color: #555; }}
.failed {{ color: #b00; }} .changed {{ color: #c60; font-weight: bold; }}
</style></head>
<body>
<h1>gencompile gallery</h1>
<p class="meta">{count} scenes</p>
<div class="grid">
{cards}
</div>
<script>
// Marks the page once every image has loaded (or failed), for checks in a browser.
window.addEventListener("load", () => {{
  const imgs = [...document.images];
  const ok = imgs.filter(i => i.complete && i.naturalWidth > 0).length;
  document.body.dataset.images = ok + "/" + imgs.length;
}});
</script>
</body></html>
"""


def write_gallery(out_dir: str, results) -> str:
    """Write out_dir/index.html for batch results; returns its path."""
    by_scene: dict = {}
    for r in results:
        by_scene.setdefault(r.name, []).append(r)
    cards = []
    for name, rs in by_scene.items():
        png = next((r for r in rs if r.target == "png" and r.status != "failed"), None)
        img = ""
        if png:
            thumb = _thumbnail(png.output, os.path.join(out_dir, "thumbs"))
            img = (f'<a href="{html.escape(os.path.basename(png.output))}"><img src="thumbs/'
                   f'{html.escape(os.path.basename(thumb))}" alt="{html.escape(name)}"></a>')
        links = " ".join(f'<a href="{html.escape(os.path.basename(r.output))}">{r.target}</a>'
                         for r in rs if r.status != "failed")
        notes = []
        for r in rs:
            if r.status == "failed":
                notes.append(f'<span class="failed">{r.target} failed</span>')
            if r.changed:
                notes.append(f'<span class="changed">changed (psnr {r.psnr:.1f} dB)</span>')
        seconds = png.seconds if png else sum(r.seconds for r in rs)
        cards.append(f'<div class="card">{img}<h2>{html.escape(name)}</h2>'
                     f'<div class="meta">render {seconds:.2f} s {" ".join(notes)}</div>'
                     f'<div class="links">{links}</div></div>')
    path = os.path.join(out_dir, "index.html")
    write_atomic(path, _PAGE.format(count=len(by_scene), cards="\n".join(cards)))
    return path


def _thumbnail(png: str, folder: str, size=(240, 180)) -> str:
    """A small copy of a render for the contact sheet (made again only when older)."""
    from PIL import Image

    os.makedirs(folder, exist_ok=True)
    thumb = os.path.join(folder, os.path.basename(png))
    if not os.path.exists(thumb) or os.path.getmtime(thumb) < os.path.getmtime(png):
        import io
        buf = io.BytesIO()
        with Image.open(png) as im:
            im.thumbnail(size)
            im.save(buf, format="PNG")
        write_atomic(thumb, buf.getvalue())
    return thumb
