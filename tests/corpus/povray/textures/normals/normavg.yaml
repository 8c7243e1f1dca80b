# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/textures/normals/normavg.pov (CC-BY 3.0, Persistence of Vision
# Raytracer Pty. Ltd.; see the original beside this file), translated: weighted averages
# of normal maps on four clipped planes, white and shiny by the scene's #default.
settings: {assumed_gamma: 1.0, number_of_waves: 1}
camera:
  location: [0, 3, -31]
  right: x*image_width/image_height
  direction: 3*z
lights:
  - {location: [500, 500, -300], color: White*.75}
  - {location: [-500, 50, -300], color: White*.25}
define:
  Thing:                                    # plane{z, 0.1 hollow on clipped_by{box{-2, 2}}}
    plane: {normal: z, distance: 0.1}
    hollow: true
    clipped_by: {box: {corner1: -2, corner2: 2}}
default: {pigment: White, finish: {phong: 1, phong_size: 100}}
objects:
  - Thing:
    material:
      normal:
        pattern: average
        normal_map:
          - [1, {pattern: gradient, direction: x, amount: -5.0, waveform: scallop_wave, scale: 0.5}]
          - [1, {pattern: gradient, direction: y, amount: -5.0, waveform: scallop_wave, scale: 0.5}]
    translate: [-3, 5.5, 0]
  - Thing:
    material:
      normal:
        pattern: average
        normal_map:
          - [1, {pattern: gradient, direction: x, amount: 5.0, waveform: triangle_wave, scale: 0.5}]
          - [1, {pattern: gradient, direction: y, amount: 5.0, waveform: triangle_wave, scale: 0.5}]
    translate: [3, 5.5, 0]
  - Thing:
    material:
      normal:
        pattern: average
        normal_map:
          - [3.0, {pattern: gradient, direction: x, amount: 5.0, waveform: triangle_wave, scale: 0.5}]
          - [1.0, {pattern: gradient, direction: y, amount: 5.0, waveform: triangle_wave, scale: 0.5}]
    translate: [-3, 1, 0]
  - Thing:
    material:
      normal:
        pattern: average
        normal_map:
          - [1, {waves: 2.0, frequency: 3, translate: [1, 1, 0]}]
          - [1, {waves: 2.0, frequency: 3, translate: [-1, -1, 0]}]
    translate: [3, 1, 0]
