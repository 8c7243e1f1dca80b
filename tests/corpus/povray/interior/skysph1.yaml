# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/skysph1.pov (by Dieter Bayer; CC-BY 3.0, see the original
# beside this file), translated: a sky_sphere with a gradient.
settings: {assumed_gamma: 1.0}
camera:
  location: [0, 2.5, -4]
  right: x*image_width/image_height
  up: [0, 1, 0]
  angle: 65
  look_at: [0, 4, 0]
lights:
  - {location: [5, 10, -60], color: White}
environment:
  sky_sphere:
    pattern: gradient_y
    color_map: [[0.5, SkyBlue], [0.8, MidnightBlue]]
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: Green, finish: {ambient: .3, diffuse: .7}}
