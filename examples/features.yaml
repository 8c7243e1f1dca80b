# yaml-language-server: $schema=../schemas/scene.schema.json
# A tour of the rest of the language: merge, torus, matrix and rotate transforms,
# granite with turbulence and a pattern transform, a bumpy surface normal, a
# spotlight with tightness, a shadowless fill light, up/right on the camera.
params: {shear: 0.4}
camera:
  location: [0, 3.5, -7]
  look_at: [0, 0.8, 0]
  up: [0, 1, 0]
  right: [1.3333333, 0, 0]
  angle: 55
lights:
  - location: [4, 8, -4]
    color: White
    spotlight: {point_at: [0, 0, 0], radius: 15, falloff: 25, tightness: 5}
  - {location: [-6, 4, -6], color: White*0.35, shadowless: true}
environment: {background: [0.15, 0.17, 0.2]}
materials:
  stone:
    pigment:
      pattern: granite
      turbulence: 0.4
      color_map: [[0, [0.55, 0.5, 0.45]], [0.6, [0.35, 0.3, 0.28]], [1, [0.8, 0.78, 0.7]]]
      scale: 2
    normal: {bumps: 0.3, scale: 0.2}
objects:
  - plane: {normal: y, distance: 0}
    material: stone
  - merge:
      - sphere: {center: [0, 0.8, 0], radius: 0.8}
      - cylinder: {base: [-1.2, 0.8, 0], cap: [1.2, 0.8, 0], radius: 0.3}
    translate: [-2, 0, 0]
    material: {pigment: [0.9, 0.5, 0.2], finish: {specular: 0.5, roughness: 0.02}}
  - torus: {major: 0.8, minor: 0.25}
    rotate: [70, 0, 0]
    translate: [0, 1, 0]
    material: {base: T_Brass_3C}
  - box: {corner1: [-0.6, 0, -0.6], corner2: [0.6, 1.2, 0.6]}
    matrix: [1, 0, 0, shear, 1, 0, 0, 0, 1, 0, 0, 0]
    translate: [2.2, 0, 0]
    material: {pigment: SkyBlue, finish: {phong: 0.6}}
