# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example017.scad (CC0, Clifford Wolf and Marius Kintel),
# translated in its default mode "assembled": the two discs and the three tripods (the
# bottle is a `%` background object, which OpenSCAD does not export). Written in
# OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's frame (the STL
# writer swaps them back). shape_tripod's local x1..y6 are params.
params:
  thickness: 6
  locklen1: 15
  locklen2: 10
  boltlen: 15
  midhole: 10
  inner1_to_inner2: 50
  total_height: 80
  x1: 0
  x2: x1 + thickness
  x3: x2 + locklen1
  x4: x3 + thickness
  x5: x4 + inner1_to_inner2
  x6: x5 - thickness
  x7: x6 - locklen2
  x8: x7 - thickness
  x9: x8 - thickness
  x10: x9 - thickness
  y1: 0
  y2: y1 + thickness
  y3: y2 + thickness
  y4: y3 + thickness
  y5: y3 + total_height - 3*thickness
  y6: y5 + thickness
define:
  quarter_round:                        # intersection() { circle(thickness); ... }
    intersection:
      - circle: {radius: thickness}
      - square: {size: thickness*2}
        translate: [-thickness*2, 0, 0]
  shape_tripod:
    union:
      - difference:
          - polygon:
              points: [[x1, y2], [x2, y2],
                       [x2, y1], [x3, y1], [x3, y2],
                       [x4, y2], [x4, y1], [x5, y1],
                       [x5 + thickness, y3], [x5, y4],
                       [x5, y5],
                       [x6, y5], [x6, y6], [x7, y6], [x7, y5], [x8, y5],
                       [x8, y6], [x9, y5],
                       [x9, y4], [x10, y3],
                       [x2, y3]]
          - circle: {radius: thickness}
            translate: [x10, y4, 0]
          - circle: {radius: thickness}
            translate: [x5 + thickness, y4, 0]
      - square: {size: [boltlen - thickness, thickness*2]}
        translate: [x5, y1, 0]
      - circle: {radius: thickness}
        translate: [x5 + boltlen - thickness, y2, 0]
      - quarter_round:
        translate: [x2, y2, 0]
      - quarter_round:
        translate: [x8, y5, 0]
  shape_inner_disc:
    difference:
      - circle: {radius: midhole + boltlen + 2*thickness + locklen2}
      - repeat: {alpha: [0, 120, 240]}
        square: {size: [thickness, locklen2], center: true}
        translate: [0, midhole + boltlen + thickness + locklen2/2, 0]
        rotate: [0, 0, alpha]
      - circle: {radius: midhole + boltlen}
  shape_outer_disc:
    difference:
      - circle: {radius: midhole + boltlen + inner1_to_inner2 + 2*thickness + locklen1}
      - repeat: {alpha: [0, 120, 240]}
        square: {size: [thickness, locklen1], center: true}
        translate: [0, midhole + boltlen + inner1_to_inner2 + thickness + locklen1/2, 0]
        rotate: [0, 0, alpha]
      - circle: {radius: midhole + boltlen + inner1_to_inner2}
  assembled:
    union:
      - linear_extrude: {height: thickness, profile: {shape_inner_disc: }}
        translate: [0, 0, total_height - thickness]
      - linear_extrude: {height: thickness, profile: {shape_outer_disc: }}
      - repeat: {alpha: [0, 120, 240]}
        linear_extrude: {height: thickness, center: true, profile: {shape_tripod: }}
        transform:
          - rotate: [90, 0, -90]
          - translate: [0, thickness*2 + locklen1 + inner1_to_inner2 + boltlen + midhole, 0]
          - rotate: [0, 0, alpha]
        material: [0.7, 0.7, 1]
objects:
  - assembled:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
