"""Tessellation options from the command line, without importing manifold3d."""
from __future__ import annotations


def quality_from(segments, fa, fs, fuse_contacts=0.0, openscad_spheres=False):
    """A gencompile.mesh.Quality, imported only when a mesh target needs it."""
    from .mesh import Quality
    return Quality(segments=segments, fa=fa, fs=fs, fuse_contacts=fuse_contacts,
                   openscad_spheres=openscad_spheres)
