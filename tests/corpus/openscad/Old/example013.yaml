# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example013.scad (CC0, Clifford Wolf and Marius Kintel),
# translated: the intersection of three extrudes of example013.dxf (every layer: four
# references to one block), along z, x and y. Written in OpenSCAD's z-up frame, then the
# matrix swapping y and z into gencompile's frame (the STL writer swaps them back).
define:
  drawing: {dxf: {file: example013.dxf}}
objects:
  - intersection:
      - linear_extrude: {height: 100, center: true, profile: {drawing: }}
      - linear_extrude: {height: 100, center: true, profile: {drawing: }}
        rotate: [0, 90, 0]
      - linear_extrude: {height: 100, center: true, profile: {drawing: }}
        rotate: [90, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
