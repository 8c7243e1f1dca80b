# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Advanced/offset.scad (CC0), translated: written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL writer swaps
# them back). The `%` background cylinder and sphere are not exported by OpenSCAD and are
# left out; the module outline(wall) is written out for its one use (wall = 2).
params:
  foot_height: 20
  wall: 2
objects:
  - linear_extrude:
      height: foot_height
      scale: 0.5
      profile:
        offset:
          r: 10
          profile: {square: {size: 50, center: true}}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - linear_extrude:
      height: 20
      profile:
        difference:                     # outline(wall = 2) circle(15)
          - offset: {r: wall/2, profile: {circle: {radius: 15}}}
          - offset: {r: -wall/2, profile: {circle: {radius: 15}}}
    translate: [0, 0, foot_height]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
