# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/rainbow1.pov (by Dieter Bayer; CC-BY 3.0, see the original
# beside this file), translated: two rainbows under a sky_sphere; the rainbow colours
# (#declared with filter) are written by value.
settings: {assumed_gamma: 1.0}
camera:
  location: [0, 20, -100]
  angle: 85
  up: [0, 1, 0]
  right: x*image_width/image_height
environment:
  background: SkyBlue
  rainbow:
    - angle: 42.5
      width: 5
      distance: 1.0e7
      direction: [-0.2, -0.2, 1]
      jitter: 0.01
      color_map:
      - [0.000, [1.0, 0.5, 1.0, 1.0]]   # r_violet1 (filter 1)
      - [0.100, [1.0, 0.5, 1.0, 0.8]]   # r_violet2
      - [0.214, [0.5, 0.5, 1.0, 0.8]]   # r_indigo
      - [0.328, [0.2, 0.2, 1.0, 0.8]]   # r_blue
      - [0.442, [0.2, 1.0, 1.0, 0.8]]   # r_cyan
      - [0.556, [0.2, 1.0, 0.2, 0.8]]   # r_green
      - [0.670, [1.0, 1.0, 0.2, 0.8]]   # r_yellow
      - [0.784, [1.0, 0.5, 0.2, 0.8]]   # r_orange
      - [0.900, [1.0, 0.2, 0.2, 0.8]]   # r_red1
    - angle: 37
      width: 5
      distance: 1.0e7
      direction: [-0.2, -0.2, 1]
      jitter: 0.01
      color_map:
      - [0.000, [1.0, 0.5, 1.0, 1.0]]   # r_violet1 (filter 1)
      - [0.100, [1.0, 0.5, 1.0, 0.8]]   # r_violet2
      - [0.214, [0.5, 0.5, 1.0, 0.8]]   # r_indigo
      - [0.328, [0.2, 0.2, 1.0, 0.8]]   # r_blue
      - [0.442, [0.2, 1.0, 1.0, 0.8]]   # r_cyan
      - [0.556, [0.2, 1.0, 0.2, 0.8]]   # r_green
      - [0.670, [1.0, 1.0, 0.2, 0.8]]   # r_yellow
      - [0.784, [1.0, 0.5, 0.2, 0.8]]   # r_orange
      - [0.900, [1.0, 0.2, 0.2, 0.8]]   # r_red1
  sky_sphere:
    pattern: gradient_y
    color_map: [[0, SkyBlue], [1, MidnightBlue]]
    scale: 2
    translate: [-1, -1, -1]
lights:
  - {location: [100, 120, 40], color: White}
materials:
  shiny: {finish: {ambient: 0.2, diffuse: 0.6, phong: 1.0, phong_size: 20}}
objects:
  - plane: {normal: y, distance: -10}   # the checkered floor
    material:
      pigment: {pattern: checker, color_map: [[0, Yellow], [1, Green]], scale: 20}
      finish: {ambient: 0.2, diffuse: 0.8}
  - sphere: {center: [0, 25, 0], radius: 40}
    material: {base: shiny, pigment: Red}
  - sphere: {center: [-100, 150, 200], radius: 20}
    material: {base: shiny, pigment: Magenta}
  - sphere: {center: [100, 25, 100], radius: 30}
    material: {base: shiny, pigment: Red}
