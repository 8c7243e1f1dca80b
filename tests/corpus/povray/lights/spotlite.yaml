# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/lights/spotlite.pov (by Alexander Enzmann and Drew Wells; CC-BY
# 3.0, see the original beside this file), translated: spotlights, one with looks_like.
# textures.inc's Sapphire_Agate and finish.inc's Luminous are written by value.
settings: {assumed_gamma: 2.2}
camera:
  location: [0, 5, -12]
  direction: [0, 0, 1.5]
  up: [0, 1, 0]
  right: [4/3, 0, 0]
  look_at: [0, 0, 0]
lights:
  - location: [10, 10, 0]
    color: [1, 1, 0.5]
    spotlight: {point_at: [0, 1, 0], tightness: 50, radius: 11, falloff: 25}
    looks_like:
      sphere: {center: [10, 10, 0], radius: 0.5}
      material: {pigment: White, finish: {ambient: 1, diffuse: 0}}   # Luminous
  - location: [-10, 10, 0]
    color: [0.5, 0.5, 1.0]
    spotlight: {point_at: [0, 1, 0], tightness: 50, radius: 11, falloff: 25}
  - location: [0, 10, -10]
    color: [1.0, 0.1, 0.1]
    spotlight: {point_at: [0, 1, 0], tightness: 20, radius: 11, falloff: 35}
objects:
  - sphere: {center: [0, 0, 0], radius: 2}
    material:
      pigment:                            # Sapphire_Agate
        pattern: agate
        color_map: [[0.0, [0.0, 0.0, 0.9]], [0.3, [0.0, 0.0, 0.8]], [1.0, [0.0, 0.0, 0.4]]]
      finish: {specular: 0.6, ambient: 0.2, diffuse: 0.8}
  - plane: {normal: y, distance: -2.01}
    material:
      pigment: {pattern: checker, color_map: [[0, White], [1, DarkSlateGrey]], scale: 2}
      finish: {ambient: 0.2, diffuse: 0.8}
