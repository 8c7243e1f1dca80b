# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Basics/linear_extrude.scad (CC0, written in 2015 by Torsten Paul),
# translated: written in OpenSCAD's z-up frame, then the matrix swapping y and z into
# gencompile's frame (the STL writer swaps them back).
define:
  rectangle:                            # square([20, 10], center = true)
    square: {size: [20, 10], center: true}
objects:
  # simple 2D -> 3D extrusion of a rectangle
  - linear_extrude: {height: 20, profile: {rectangle: }}
    translate: [0, -30, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
    material: Red
  # using the scale parameter a frustum can be constructed
  - linear_extrude: {height: 20, scale: 0.2, profile: {rectangle: }}
    translate: [-30, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
    material: Green
  # with twist the extruded shape will rotate around the Z axis
  - linear_extrude: {height: 20, twist: 90, profile: {rectangle: }}
    translate: [30, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
    material: Cyan
  # combining both relatively complex shapes can be created
  - linear_extrude: {height: 40, twist: -360, scale: 0, center: true, slices: 200,
                     profile: {rectangle: }}
    translate: [0, 30, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
    material: Gray
