# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/csg/intee1.pov (by Dan Farmer; CC-BY 3.0, Persistence of
# Vision Raytracer Pty. Ltd.; see the original beside this file), translated: two
# crossed infinite cylinders (shapes.inc's Cylinder_X and Cylinder_Y, quadrics, written
# by value) with holes cut from each, in a layered pink marble of bozo and granite. The
# intersection's inverse members are a difference.
settings: {assumed_gamma: 1.5}
camera:
  location: [0.0, 10, -26]
  angle: 69
  right: x*image_width/image_height
  look_at: [0, -0.8, 0]
lights:
  - {location: [-10, 20, -25], color: White}
  - {location: [0, 0, 0], color: White}
define:
  Cylinder_X: {quadric: {squares: [0, 1, 1], constant: -1}}     # shapes_old.inc
  Cylinder_Y: {quadric: {squares: [1, 0, 1], constant: -1}}
objects:
  - difference:
      - intersection:
          - Cylinder_X:
          - Cylinder_Y:
      - Cylinder_X:                         # small hole
        scale: [1, 0.5, 0.5]
      - Cylinder_Y:                         # ditto
        scale: [0.5, 1, 0.5]
    material:
      layers:
        # underlying surface: very subtly mottled with bozo in pinks and grays
        - finish: {ambient: 0.25}
          pigment:
            pattern: bozo
            turbulence: 0.25
            color_map: [[0.0, [0.9, 0.75, 0.75]], [1.0, [0.6, 0.6, 0.6]]]
            scale: 0.4
        # second layer: some filter values, yet a fair amount of colour; thin veining
        - finish: {base: Glossy, phong: 0.25, phong_size: 75, brilliance: 4}
          pigment:
            pattern: granite
            color_map:
              - [0.0, {color: DustyRose, filter: 1}]
              - [0.9, {color: DustyRose, filter: 0.5}]
              - [0.9, DarkSlateGray]
              - [1.0, DarkSlateGray]
            scale: 2
    scale: 10
    rotate: y*45
