# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example011.scad (CC0), translated: a polyhedron, a square
# pyramid, its faces as OpenSCAD lists them. Written in OpenSCAD's z-up frame, then the
# matrix swapping y and z into gencompile's frame (the STL writer swaps them back).
objects:
  - polyhedron:
      points: [[10, 0, 0], [0, 10, 0], [-10, 0, 0], [0, -10, 0], [0, 0, 10]]
      faces: [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3]]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
