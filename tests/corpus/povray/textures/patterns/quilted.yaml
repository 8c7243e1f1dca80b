# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/textures/patterns/quilted.pov with its pignorm.inc, translated
# (CC-BY-3.0, (c) 1991-2013 Persistence of Vision Raytracer Pty. Ltd.).
# The quilted pattern as a pigment (T1) and as a normal (T2).
# pignorm.inc's camera sets `right x*image_width/image_height`: written for the 4:3 images
# the corpus test renders. A shape scaled before its texture in the original (`scale .75
# texture {T1}`) is written at its scaled size, so the texture stays unscaled.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 1, -14], right: [1.3333333, 0, 0], angle: 25}
lights:
  - {location: [300, 200, -700], color: [1, 1, 1]}
materials:
  T1:
    pigment: {pattern: quilted, color_map: [[0.0, Black], [0.1, Black], [0.9, White], [1.0, White]], control0: 1, control1: 1, scale: 0.3}
  T2:
    pigment: White
    normal: {quilted: 0.4, control0: 1, control1: 1, scale: 0.3}
    finish: {phong: 1, phong_size: 400, reflection: 0.1}
objects:
  - plane: {normal: y, distance: -1.01}
    material: {pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*1.1"], [1, "[1, 1, 1]*0"]]}}
  - plane: {normal: z, distance: 3.01}
    hollow: true
    material: {pigment: White*1.1}
  - sphere: {center: 0, radius: 1}
    material: T1
    translate: [-2, 2, 0]
  - sphere: {center: 0, radius: 1}
    material: T2
    translate: -2*x
  - cylinder: {base: -0.75*z, cap: 0.75*z, radius: 0.75}
    material: T1
    rotate: [-30, 30, 0]
    translate: 2*y
  - cylinder: {base: -0.75*z, cap: 0.75*z, radius: 0.75}
    material: T2
    rotate: [-30, 30, 0]
  - box: {corner1: -0.75, corner2: 0.75}
    material: T1
    rotate: [-30, 30, 0]
    translate: [2, 2, 0]
  - box: {corner1: -0.75, corner2: 0.75}
    material: T2
    rotate: [-30, 30, 0]
    translate: 2*x
