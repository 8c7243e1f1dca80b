# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/camera/orthographic.pov (by Fabien Mosen, updated by Friedrich A.
# Lohmueller; CC-BY 3.0, see the original beside this file), translated: the "orthographic" camera;
# camera-context.inc is written out in params and define.
camera:
  type: orthographic
  location: [50, 50, 30]
  look_at: [0, 10, 0]
  right: x*image_width/image_height
  angle: 35
params:   # camera-context.inc's colours
  Blue_1: [0.263, 0.345, 0.549]
  Blue_2: [0.243, 0.451, 0.765]
  Red_1: [0.761, 0.278, 0.220]
  Orange_1: [0.776, 0.482, 0.212]
  Yellow_1: [0.757, 0.604, 0.231]
  Green_1: [0.282, 0.455, 0.216]
  Green_2: [0.675, 0.671, 0.416]
  Rose_1: [0.694, 0.549, 0.514]
  Rose_2: [0.871, 0.702, 0.675]
define:   # camera-context.inc's objects
  Cubes1:
    union:
      - {box: {corner1: [0, 0, 0], corner2: [8, 8, 8]}, material: {pigment: Blue_1}}
      - {box: {corner1: [0, 0, 0], corner2: [1, 3, 6]}, translate: [9, 0, 5], material: {pigment: Yellow_1}}
      - {box: {corner1: [0, 0, 0], corner2: [1, 2, 1]}, translate: [6, 8, 1], material: {pigment: Orange_1}}
  Cubes2:
    union:
      - {box: {corner1: [0, 0, 0], corner2: [2, 6, 1]}, material: {pigment: Red_1}}
      - {box: {corner1: [0, 0, 0], corner2: [4, 2, 8]}, translate: [-4.5, 0, -1], material: {pigment: Green_1}}
      - {box: {corner1: [0, 0, 0], corner2: [3, 4, 3]}, translate: [-5, 2, 3], material: {pigment: Yellow_1}}
      - {box: {corner1: [0, 0, 0], corner2: [1, 1, 9]}, translate: [-3, 6, -2], material: {pigment: Rose_1}}
      - {box: {corner1: [0, 0, 0], corner2: [1, 3, 1.5]}, translate: [-4.5, 7, 5], material: {pigment: Blue_2}}
  Cubes3:
    union:
      - {box: {corner1: [0, 0, 0], corner2: [4, 5, 9]}, material: {pigment: Green_2}}
      - {box: {corner1: [0, 0, 0], corner2: [2, 8, 2]}, translate: [2, 5, 2], material: {pigment: Rose_2}}
      - {box: {corner1: [0, 0, 0], corner2: [2, 2, 2]}, translate: [2.2, 13, 2.4], material: {pigment: Red_1}}
      - {box: {corner1: [0, 0, 0], corner2: [4, 3, 6]}, translate: [1, 15, -1], material: {pigment: Rose_1}}
  Cubes4:
    union:
      - {box: {corner1: [0, 0, 0], corner2: [4, 22, 3]}, material: {pigment: Green_2}}
      - {box: {corner1: [0, 0, 0], corner2: [2, 8, 2]}, translate: [3, 0, 5], material: {pigment: Orange_1}}
settings: {assumed_gamma: 1.0}
environment:
  sky_sphere: [0.859, 0.910, 0.831]
lights:
  - {location: [100, 120, 130], color: White*2}
objects:
  - box: {corner1: [-15, 0, -15], corner2: [15, -1, 15]}
    material:
      pigment: {pattern: checker, color_map: [[0, White], [1, Gray90]], scale: 5}
      finish: {reflection: {min: .1}}
  - {Cubes1: , translate: [5, 0, -5]}
  - {Cubes2: , translate: [9, 8, -6]}
  - {Cubes3: , translate: [-15, 0, 5]}
  - {Cubes4: , translate: [-10, 0, -5]}
  - sphere: {center: [-2, 3, 14], radius: 3}
    material: {pigment: SteelBlue, finish: {phong: .2, reflection: {min: .3}}}
