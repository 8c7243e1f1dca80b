# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/incdemo/woods/whiteash.pov (CC-BY 3.0, Persistence of Vision
# Raytracer Pty. Ltd.; see the original beside this file), translated: woods.inc's
# P_WoodGrain3A with whiteash.map's M_WhiteAsh (both library data) on a stack of shapes.
# A #version 3.6 scene without assumed_gamma: POV-Ray 3.7 renders it without gamma
# correction, for both.
version: 3.6
camera:
  location: [0, 10, -20]
  direction: [0, 0, 3]
  right: x*1.33
  look_at: 1.5*y
lights:
  - {location: [-50, 50, -1000], color: Gray75}
  - {location: [50, 30, -20], color: White}
environment:
  background: Gray30
define:
  Stack:
    union:
      - sphere: {center: [0, 4, 0], radius: 1}
      - cone: {base: -y, base_radius: 1, cap: y, cap_radius: 0.5}
        translate: 2*y
      - box: {corner1: -1, corner2: 1}
    no_shadow: true
objects:
  - Stack:
    material:
      pigment: {base: P_WoodGrain3A, color_map: M_WhiteAsh, rotate: x*85}
