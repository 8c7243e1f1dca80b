"""3MF for printing: one named, coloured object per top-level solid, deterministic bytes.

Written directly (a zip of three XML parts) rather than with trimesh's writer, whose
output carries random UUIDs and so differs on every run.
"""
from __future__ import annotations

import io
import zipfile

import numpy as np

from gencompile.pbr import pbr
from gencompile.text import source_name, xml_attr, xml_text

from . import _meshio

NAME = "3mf"
EXTENSIONS = (".3mf",)
DESCRIPTION = "3MF: named, coloured solids for printing, with units"
SUPPORTS = _meshio.SUPPORTS

_CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
  <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
  <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"""

_RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
  <Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"""


def _hex(rgba) -> str:
    r, g, b, a = (int(round(255 * float(np.clip(x, 0, 1)))) for x in rgba)
    return f"#{r:02X}{g:02X}{b:02X}" + (f"{a:02X}" if a < 255 else "")


def emit(scene, options: dict | None = None, result=None) -> bytes:
    """The scene's printable solids as a 3MF package (warnings, report: `result`)."""
    options = {} if options is None else options
    result = _meshio.result_of(result)
    unit = _meshio.UNITS.get(options.get("units", "mm"), "millimeter")
    solids = _meshio.solids(scene, options, result)
    if not solids:
        from gencompile.diagnostics import BackendError
        raise BackendError("the scene has no finite solid to print")
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n',
           f'<model unit="{unit}" xml:lang="en-US" '
           'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">\n',
           ' <metadata name="Application">gencompile</metadata>\n',
           f' <metadata name="Title">{xml_text(source_name(scene.source_file))}</metadata>\n',
           ' <resources>\n  <basematerials id="1">\n']
    for k, s in enumerate(solids):
        name = _meshio.material_name(s.material, k)
        out.append(f'   <base name={xml_attr(name)} '
                   f'displaycolor="{_hex(pbr(s.material, scene.default_finish).base_color)}"/>\n')
    out.append("  </basematerials>\n")
    for k, s in enumerate(solids):
        v, f = _meshio.printable_arrays(s, options, result)
        out.append(f'  <object id="{k + 2}" type="model" name={xml_attr(s.name)} '
                   f'pid="1" pindex="{k}">\n   <mesh>\n    <vertices>\n')
        out.append(_meshio.rows('     <vertex x="%.9g" y="%.9g" z="%.9g"/>\n', v))
        out.append("    </vertices>\n    <triangles>\n")
        out.append(_meshio.rows('     <triangle v1="%d" v2="%d" v3="%d"/>\n', f))
        out.append("    </triangles>\n   </mesh>\n  </object>\n")
    _meshio.finish_report(result)
    out.append(" </resources>\n <build>\n")
    for k in range(len(solids)):
        out.append(f'  <item objectid="{k + 2}"/>\n')
    out.append(" </build>\n</model>\n")
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, data in (("[Content_Types].xml", _CONTENT_TYPES), ("_rels/.rels", _RELS),
                           ("3D/3dmodel.model", "".join(out))):
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, data)
    return buf.getvalue()
