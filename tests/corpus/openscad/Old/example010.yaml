# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example010.scad (CC0, Clifford Wolf and Marius Kintel),
# translated: the intersection of the surface of example010.dat (beside this file, a
# 46x46 table of heights written by Octave) and the same surface turned 45 degrees about
# z. Written in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's
# frame (the STL writer swaps them back).
define:
  heights: {surface: {file: example010.dat, center: true}}
objects:
  - intersection:
      - heights:
      - heights:
        rotate: [0, 0, 45]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
