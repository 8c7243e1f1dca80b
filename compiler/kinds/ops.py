"""Operations over child objects that are not booleans: convex hull, Minkowski sum."""
from __future__ import annotations

from . import Field, Kind, register

register(Kind("hull", (Field("children", "children"),),
              doc="The convex hull of all members (OpenSCAD's hull(); POV-Ray: a mesh2)."))

register(Kind("minkowski", (Field("children", "children"),),
              doc="The Minkowski sum of the members: the first swept over each of the "
                  "others (OpenSCAD's minkowski(); POV-Ray: a mesh2)."))
