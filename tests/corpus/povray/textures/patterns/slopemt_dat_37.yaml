# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/textures/patterns/slopemt_dat_37.pov (by Rune S. Johansen; CC-BY
# 3.0, Persistence of Vision Raytracer Pty. Ltd.; see the original beside this file),
# translated: the height data SLOPEMT.POV reads, a plane seen from above with wrinkles
# under a transmitting spherical layer. A #version 3.6 scene with its own assumed_gamma;
# hf_gray_16 is written as in the original (POV-Ray 3.7 ignores it in a scene, for both).
version: 3.6
settings: {assumed_gamma: 2.2, noise_generator: 1, hf_gray_16: true}
camera: {location: 22*y, up: y, right: x, look_at: 0}
lights:
  - {location: y, color: [1, 1, 1]}          # color 1
objects:
  - plane: {normal: y, distance: 0}
    material:
      layers:
        - pigment: {pattern: wrinkles, scale: 0.8, color_map: [[0.0, [0.3, 0.3, 0.3]], [1.0, [1.6, 1.6, 1.6]]]}
          finish: {ambient: 0, diffuse: 1}
        - pigment:
            pattern: spherical
            translate: -0.2*x
            color_map:
              - [0.0, [1, 1, 1, 0, 1.0]]
              - [0.3, [1, 1, 1, 0, 0.3]]
              - [1.0, [1, 1, 1, 0, 0.0]]
          finish: {ambient: 0, diffuse: 1}
