# yaml-language-server: $schema=../schemas/scene.schema.json
# POV-Ray's quadrics: shapes.inc's crossed infinite cylinders with holes (a Steinmetz
# solid), a paraboloid clipped by a box and a hyperboloid of one sheet
# inside a cylinder.
# Mesh targets build each quadric inside the bounds of what it meets.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 4, -9], look_at: [0, 0.3, 0], angle: 45}
lights:
  - {location: [-6, 10, -8], color: White}
  - {location: [6, 3, -6], color: White*0.35, shadowless: true}
define:
  Cylinder_X: {quadric: {squares: [0, 1, 1], constant: -1}}   # shapes.inc's
  Cylinder_Y: {quadric: {squares: [1, 0, 1], constant: -1}}
objects:
  - plane: {normal: y, distance: -1.2}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.75]], [1, [0.35, 0.4, 0.45]]]}}
  - difference:
      - intersection: [{Cylinder_X: }, {Cylinder_Y: }]
      - Cylinder_X:
        scale: [1, 0.45, 0.45]
      - Cylinder_Y:
        scale: [0.45, 1, 0.45]
    rotate: [0, 40, 0]
    material: {pigment: [0.85, 0.45, 0.4], finish: {phong: 0.6, phong_size: 60}}
  - quadric: {squares: [1, 0, 1], linear: [0, -1, 0]}          # x² + z² < y: a paraboloid
    clipped_by: {box: {corner1: [-1, -1.2, -1], corner2: [1, 0.9, 1]}}
    translate: [-2.6, -0.6, 0]
    material: {pigment: [0.3, 0.6, 0.85]}
  - intersection:                                             # x² - y² + z² < 0.25
      - quadric: {squares: [1, -1, 1], constant: -0.25}
      - cylinder: {base: -1.2*y, cap: y, radius: 1.2}
    translate: [2.6, 0, 0.5]
    material: {pigment: [0.45, 0.75, 0.35]}
