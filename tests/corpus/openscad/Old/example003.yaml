# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example003.scad (CC0), translated: written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL swaps back).
define:
  centred_cube:                         # cube(size, center = true)
    params: [size]
    box: {corner1: -size/2, corner2: size/2}
  example003:
    difference:
      - union:
          - centred_cube: {size: [30, 30, 30]}
          - centred_cube: {size: [40, 15, 15]}
          - centred_cube: {size: [15, 40, 15]}
          - centred_cube: {size: [15, 15, 40]}
      - union:
          - centred_cube: {size: [50, 10, 10]}
          - centred_cube: {size: [10, 50, 10]}
          - centred_cube: {size: [10, 10, 50]}
objects:
  - example003:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
