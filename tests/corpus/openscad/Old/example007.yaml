# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example007.scad (CC0, Clifford Wolf and Marius Kintel),
# translated: the clip (the default; cutview() is commented out in the original), a
# rotate_extrude of the DXF layer "dorn" at its own $fn = 0, $fa = 12, $fs = 2 (segments,
# fa, fs here, inherited by the layer's import), minus two cutouts, each the
# intersection of two linear_extrudes of DXF layers. example007.dxf is beside this file;
# its layer "dorn" is an open path, which OpenSCAD closes (`close: true`).
# Written in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's
# frame (the STL writer swaps them back). OpenSCAD applies the innermost transform
# first; a mapping here applies its transforms in the order written.
define:
  cutout:
    intersection:
      - linear_extrude:
          height: 100
          profile: {dxf: {file: example007.dxf, layer: cutout1}}
        transform:
          - translate: [0, 0, -50]
          - rotate: [90, 0, 0]
      - linear_extrude:
          height: 100
          profile: {dxf: {file: example007.dxf, layer: cutout2}}
        transform:
          - translate: [0, 0, -50]
          - rotate: [90, 0, 0]
          - rotate: [0, 0, 90]
  clip:
    difference:
      - rotate_extrude:
          profile: {dxf: {file: example007.dxf, layer: dorn, close: true}}
        segments: 0
        fa: 12
        fs: 2
      - repeat: {r: [0, 90]}
        cutout:
        rotate: [0, 0, r]
objects:
  - clip:
    translate: [0, 0, -10]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
