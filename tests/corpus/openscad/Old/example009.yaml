# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example009.scad (CC0, Clifford Wolf and Marius Kintel),
# translated: the fan, the intersection of a twisted linear_extrude of the DXF layer
# "fan_top" and a rotate_extrude of the layer "fan_side" (moved by its origin [0, -40];
# an open path along the axis, which OpenSCAD closes: `close: true`).
# The body and the two plates are `%` background objects, which OpenSCAD does not
# export: they are left out here too. The dimensions come from the drawing, as the
# original's dxf_dim and dxf_cross read them (example009.dxf is beside this file). Written
# in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's frame (the
# STL writer swaps them back).
params:
  bodywidth: {dxf_dim: {file: example009.dxf, name: bodywidth}}
  fanwidth: {dxf_dim: {file: example009.dxf, name: fanwidth}}
  platewidth: {dxf_dim: {file: example009.dxf, name: platewidth}}
  fan_side_center: {dxf_cross: {file: example009.dxf, layer: fan_side_center}}
  fanrot: {dxf_dim: {file: example009.dxf, name: fanrot}}
objects:
  - intersection:
      - linear_extrude:
          height: fanwidth
          center: true
          twist: -fanrot
          profile: {dxf: {file: example009.dxf, layer: fan_top}}
      - rotate_extrude:
          profile: {dxf: {file: example009.dxf, layer: fan_side, origin: [0, -40],
                         close: true}}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
