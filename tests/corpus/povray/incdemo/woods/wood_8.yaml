# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/incdemo/woods/wood_8.pov with its testcam.inc and testobjs.inc,
# translated (CC-BY-SA-3.0, (c) 1991-2013 Persistence of Vision Raytracer Pty. Ltd.).
# Eighteen two-layer textures: woods.inc's P_WoodGrain8A/B with woodmaps.inc's colour maps,
# from gencompile's library data. testcam.inc's `right x*image_width/image_height` is
# written for the 4:3 images the corpus test renders; `texture { TestN rotate x*Angle }`
# rotates each layer's pigment (Angle = 87).

camera: {location: [0, 0, -120], angle: 5.4, right: [1.3333333, 0, 0], look_at: [0, 1.1, 0]}
lights:
  - {location: [500, 500, -1000], color: White}
environment: {background: Gray30}
settings: {assumed_gamma: 1.0}
default: {finish: {specular: 0.5, roughness: 0.0025}}
materials:
  test1:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood1A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood1B, rotate: [87, 0, 0]}}
  test2:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood2A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood2B, rotate: [87, 0, 0]}}
  test3:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood3A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood3B, rotate: [87, 0, 0]}}
  test4:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood4A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood4B, rotate: [87, 0, 0]}}
  test5:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood5A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood5B, rotate: [87, 0, 0]}}
  test6:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood6A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood6B, rotate: [87, 0, 0]}}
  test7:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood7A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood7B, rotate: [87, 0, 0]}}
  test8:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood8A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood8B, rotate: [87, 0, 0]}}
  test9:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood9A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood9B, rotate: [87, 0, 0]}}
  test10:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood10A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood10B, rotate: [87, 0, 0]}}
  test11:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood11A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood11B, rotate: [87, 0, 0]}}
  test12:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood12A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood12B, rotate: [87, 0, 0]}}
  test13:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood13A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood13B, rotate: [87, 0, 0]}}
  test14:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood14A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood14B, rotate: [87, 0, 0]}}
  test15:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood15A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood15B, rotate: [87, 0, 0]}}
  test16:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood16A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood16B, rotate: [87, 0, 0]}}
  test17:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood17A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood17B, rotate: [87, 0, 0]}}
  test18:
    layers:
      - {pigment: {base: P_WoodGrain8A, color_map: M_Wood18A, rotate: [87, 0, 0]}}
      - {pigment: {base: P_WoodGrain8B, color_map: M_Wood18B, rotate: [87, 0, 0]}}
define:
  test:                               # testcam.inc's Test, of shapes_old.inc's Cube, Disk_X, Disk_Y
    intersection:
      - intersection:
          - box: {corner1: -1, corner2: 1}
            scale: [1, 1, 0.95]
          - cylinder: {base: x, cap: -x, radius: 1}
            scale: 1.15
      - cylinder: {base: y, cap: -y, radius: 1}
        scale: 1.15
objects:
  - union:
      - test:
        material: test1
        translate: [-4.2, 4.2, 0]
      - test:
        material: test2
        translate: [-2.1, 4.2, 0]
      - test:
        material: test3
        translate: [0, 4.2, 0]
      - test:
        material: test4
        translate: [2.1, 4.2, 0]
      - test:
        material: test5
        translate: [4.2, 4.2, 0]
      - test:
        material: test6
        translate: [-4.2, 2.1, 0]
      - test:
        material: test7
        translate: [-2.1, 2.1, 0]
      - test:
        material: test8
        translate: [0, 2.1, 0]
      - test:
        material: test9
        translate: [2.1, 2.1, 0]
      - test:
        material: test10
        translate: [4.2, 2.1, 0]
      - test:
        material: test11
        translate: [-4.2, 0, 0]
      - test:
        material: test12
        translate: [-2.1, 0, 0]
      - test:
        material: test13
        translate: [0, 0, 0]
      - test:
        material: test14
        translate: [2.1, 0, 0]
      - test:
        material: test15
        translate: [4.2, 0, 0]
      - test:
        material: test16
        translate: [-4.2, -2.1, 0]
      - test:
        material: test17
        translate: [-2.1, -2.1, 0]
      - test:
        material: test18
        translate: [0, -2.1, 0]
