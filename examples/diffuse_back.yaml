# yaml-language-server: $schema=../schemas/scene.schema.json
# Diffuse backside illumination (POV-Ray 3.7's `diffuse AMOUNT, BACKSIDE`): three thin
# discs, like paper or leaves, lit from behind by a warm light. The backside amount (0,
# 0.3, 0.6 from left to right) is how much of that light shows through on the side the
# camera sees; the front light is a weak cool fill.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 1.6, -5], look_at: [0, 0.9, 0], angle: 50}
lights:
  - {location: [2, 6, 8], color: [1, 0.85, 0.6]}
  - {location: [-6, 4, -6], color: [0.25, 0.3, 0.4]}
environment: {background: [0.05, 0.06, 0.1]}
objects:
  - plane: {normal: y, distance: 0}
    material:
      pigment: {pattern: checker, color_map: [[0, [0.6, 0.6, 0.6]], [1, [0.3, 0.3, 0.35]]]}
  - repeat: {i: {from: 0, to: 2}}
    disc: {center: [i*1.6 - 1.6, 1, 0], normal: [0, 0, -1], radius: 0.7}
    material:
      pigment: [0.9, 0.9, 0.8]
      finish: {diffuse: [0.6, i*0.3]}
