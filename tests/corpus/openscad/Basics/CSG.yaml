# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Basics/CSG.scad (CC0), translated. OpenSCAD's frame is right-handed
# with z up: the objects are written in it, and each top-level object ends with the matrix
# that swaps y and z into gencompile's (POV-Ray's) frame; the STL writer swaps them back.
objects:
  - union:
      - box: {corner1: [-7.5, -7.5, -7.5], corner2: [7.5, 7.5, 7.5]}   # cube(15, center=true)
      - sphere: {radius: 10}
    translate: [-24, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - intersection:
      - box: {corner1: [-7.5, -7.5, -7.5], corner2: [7.5, 7.5, 7.5]}
      - sphere: {radius: 10}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - difference:
      - box: {corner1: [-7.5, -7.5, -7.5], corner2: [7.5, 7.5, 7.5]}
      - sphere: {radius: 10}
    translate: [24, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
