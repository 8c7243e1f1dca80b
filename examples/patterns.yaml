# yaml-language-server: $schema=../schemas/scene.schema.json
# Patterns, their modifiers and maps, layered textures and POV-Ray's library textures.
camera: {location: [0, 5, -11], look_at: [0, 0.6, 0], angle: 42}
lights:
  - {location: [-20, 30, -25], color: White}
  - {location: [25, 10, -20], color: White*0.4, shadowless: true}
settings: {assumed_gamma: 1.0}
environment: {background: [0.55, 0.6, 0.7]}
objects:
  - plane: {normal: y, distance: 0}           # a texture_map: each brick and joint its own texture
    material:
      pattern: brick
      brick_size: [1, 0.5, 1]
      mortar: 0.05
      texture_map:
        - [0, {pigment: Gray80, normal: {bumps: 0.4, scale: 0.05}}]
        - [1, {pigment: {pattern: granite, color_map: [[0, [0.6, 0.25, 0.15]], [1, [0.35, 0.12, 0.08]]]},
               finish: {phong: 0.3, phong_size: 20}}]
  - sphere: {center: [-3.3, 1, 0], radius: 1}  # gradient along a vector, warped, triangle wave
    material:
      pigment:
        pattern: gradient
        direction: [1, 1, 0]
        color_map: [[0, [0.1, 0.2, 0.7]], [1, [1, 0.9, 0.3]]]
        waveform: triangle_wave
        warp: [{turbulence: [0.5, 0.3, 0.5], octaves: 4}]
        scale: 0.5
      finish: {phong: 0.8, phong_size: 80}
  - sphere: {center: [-1.1, 1, 0], radius: 1}  # a pigment_map: bozo between a colour and a pattern
    material:
      pigment:
        pattern: bozo
        turbulence: 0.3
        pigment_map:
          - [0.3, [0.9, 0.9, 0.95]]
          - [0.7, {pattern: hexagon, color_map: [[0, Red], [0, White], [0, Navy]], scale: 0.15}]
        scale: 0.6
  - sphere: {center: [1.1, 1, 0], radius: 1}   # woods.inc's T_Wood1: two layers, as data
    material: T_Wood1
    rotate: [0, 60, 0]
  - sphere: {center: [3.3, 1, 0], radius: 1}   # a normal averaging two patterns
    material:
      pigment: [0.85, 0.85, 0.8]
      normal:
        pattern: average
        normal_map:
          - [1, {pattern: gradient, direction: x, amount: 3, waveform: scallop_wave, scale: 0.3}]
          - [1, {waves: 1, frequency: 4}]
      finish: {phong: 1, phong_size: 120, reflection: 0.1}
  - box: {corner1: [-0.6, 0, -0.6], corner2: [0.6, 1.2, 0.6]}   # layers you write yourself
    translate: [-2.2, 0, -2.3]
    material:
      layers:
        - {pigment: {pattern: crackle, color_map: [[0, Black], [0.05, Black], [0.1, [0.9, 0.8, 0.6]], [1, [0.9, 0.8, 0.6]]], scale: 0.3}}
        - {pigment: {pattern: spotted, color_map: [[0, [0.2, 0.5, 0.2, 0, 0.2]], [0.5, [1, 1, 1, 0, 1]], [1, [1, 1, 1, 0, 1]]], scale: 0.2}}
  - box: {corner1: [-0.6, 0, -0.6], corner2: [0.6, 1.2, 0.6]}   # stones.inc and a finish.inc finish
    translate: [0, 0, -2.3]
    material: T_Stone21
  - box: {corner1: [-0.6, 0, -0.6], corner2: [0.6, 1.2, 0.6]}
    translate: [2.2, 0, -2.3]
    material: {pigment: {pattern: mandel, iterations: 40, color_map: [[0, Black], [0.3, Orange], [1, Yellow]], scale: 0.4, rotate: [90, 0, 0]},
               finish: Phong_Glossy}
