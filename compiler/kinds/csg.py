"""Constructive solid geometry: operations over a list of child objects."""
from __future__ import annotations

from . import Field, Kind, register

for _op, _doc in (("union", "All members together."),
                  ("merge", "A union without the inner surfaces (meshes: a union)."),
                  ("intersection", "What all members share."),
                  ("difference", "The first member minus the others.")):
    register(Kind(_op, (Field("children", "children"),), doc=_doc, family="CSG"))
