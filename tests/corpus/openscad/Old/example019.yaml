# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example019.scad (CC0), translated: a function over a table of
# [key, value] pairs with lookup(), and a generator of cones. Written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL swaps back).
params:
  heights: [[-200, 5], [-50, 20], [-20, 18], [80, 25], [150, 2]]
functions:
  get_cylinder_h: {params: [p], value: "lookup(p, heights)"}
objects:
  - union:
      - repeat: {i: {from: -100, to: 100, step: 5}}
        # translate([i, 0, -30]) cylinder(r1 = 6, r2 = 2, h = get_cylinder_h(i)*3)
        cone: {base: "[i, 0, -30]", base_radius: 6, cap: "[i, 0, get_cylinder_h(i)*3 - 30]",
               cap_radius: 2}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
