# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example001.scad (CC0), translated: a function, a module with
# params and the module's local variables as `let` names. Written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL swaps back).
functions:
  r_from_dia: {params: [d], value: d/2}
define:
  rotcy:                            # rotate(90, rot) cylinder(r = r, h = h, center = true)
    params: [rot, r, h]
    cylinder: {base: "[0, 0, -h/2]", cap: "[0, 0, h/2]", radius: r}
    rotate: 90*rot                  # rot is an axis (or zero): 90 degrees about it
  example001:
    let: {size: 50, hole: 25, cy_r: r_from_dia(hole), cy_h: r_from_dia(size*2.5)}
    difference:
      - sphere: {radius: r_from_dia(size)}
      - rotcy: {rot: [0, 0, 0], r: cy_r, h: cy_h}
      - rotcy: {rot: [1, 0, 0], r: cy_r, h: cy_h}
      - rotcy: {rot: [0, 1, 0], r: cy_r, h: cy_h}
objects:
  - example001:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
