# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/caustic2.pov (CC-BY 3.0, see the original beside this
# file), translated: faked caustics under a bumpy water surface.
settings: {assumed_gamma: 1}
lights:
  - {location: [0, 50, 0], color: White}
camera:
  angle: 65
  location: [0, 6, -15]
  right: x*image_width/image_height
  look_at: [0, 2, 0]
objects:
  - plane: {normal: y, distance: 0}   # the sea floor
    material: {pigment: Gray60, finish: {ambient: 0.1, diffuse: 0.7}}
  - plane: {normal: y, distance: 10}  # the water surface
    hollow: true
    material:
      pigment: [0.7, 0.7, 1.0, 0.9]     # red 0.7 green 0.7 blue 1.0 filter 0.9
      finish: {reflection: 0.7}
      interior: {ior: 1.1, caustics: 1.0}
      normal: {bumps: 0.5, translate: [-5, 0, 10]}   # given after the translate: not moved by it
    translate: [5, 0, -10]
