# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example022.scad (CC0), translated: a module with a vector
# param indexed by loop variables (size[axis], size[(axis + 1) % 3]), a list of
# rotations picked per instance (rot[axis]) and loops over lists of expressions.
# (sidesonly is 1 or 0: gencompile's conditions are numbers; x, y, z are px, py, pz:
# x, y and z are gencompile's axis vectors.) Written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL swaps back).
define:
  centred_cube:                               # cube(size, center = true)
    params: [size]
    box: {corner1: -size/2, corner2: size/2}
  roundedBox:                                 # module roundedBox(size, radius, sidesonly)
    params: [size, radius, sidesonly]
    let: {rot: [[0, 0, 0], [90, 0, 90], [90, 90, 0]]}
    if: sidesonly
    then:
      union:
        - centred_cube: {size: "size - [2*radius, 0, 0]"}
        - centred_cube: {size: "size - [0, 2*radius, 0]"}
        - repeat:
            px: "[radius - size[0]/2, -radius + size[0]/2]"
            py: "[radius - size[1]/2, -radius + size[1]/2]"
          # translate([x, y, 0]) cylinder(r = radius, h = size[2], center = true)
          cylinder: {base: "[px, py, -size[2]/2]", cap: "[px, py, size[2]/2]", radius: radius}
    else:
      union:
        - centred_cube: {size: "[size[0], size[1] - radius*2, size[2] - radius*2]"}
        - centred_cube: {size: "[size[0] - radius*2, size[1], size[2] - radius*2]"}
        - centred_cube: {size: "[size[0] - radius*2, size[1] - radius*2, size[2]]"}
        - repeat:
            axis: {from: 0, to: 2}
            px: "[radius - size[axis]/2, -radius + size[axis]/2]"
            py: "[radius - size[(axis + 1) % 3]/2, -radius + size[(axis + 1) % 3]/2]"
          let: {h: "size[(axis + 2) % 3] - 2*radius"}
          # rotate(rot[axis]) translate([x, y, 0]) cylinder(h = ..., r = radius, center = true)
          cylinder: {base: "[px, py, -h/2]", cap: "[px, py, h/2]", radius: radius}
          rotate: "rot[axis]"
        - repeat:
            px: "[radius - size[0]/2, -radius + size[0]/2]"
            py: "[radius - size[1]/2, -radius + size[1]/2]"
            pz: "[radius - size[2]/2, -radius + size[2]/2]"
          sphere: {center: "[px, py, pz]", radius: radius}
objects:
  - roundedBox: {size: [20, 30, 40], radius: 5, sidesonly: 1}
    translate: [-15, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - roundedBox: {size: [20, 30, 40], radius: 5, sidesonly: 0}
    translate: [15, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
