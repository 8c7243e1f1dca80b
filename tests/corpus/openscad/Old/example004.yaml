# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example004.scad (CC0), translated: a cube minus a sphere, written
# in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's frame.
define:
  example004:
    difference:
      - box: {corner1: [-15, -15, -15], corner2: [15, 15, 15]}    # cube(30, center = true)
      - sphere: {radius: 20}
objects:
  - example004:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
