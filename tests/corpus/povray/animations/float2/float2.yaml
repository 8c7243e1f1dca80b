# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/animations/float2/float2.pov (CC-BY-SA 3.0, by the POV-Ray Team),
# translated: five labels made by concat() and str(x, 0, 2) (gencompile's format(), as
# OpenSCAD's str() has the name str), each with a sphere at the value it prints, for
# floor, ceil, int and abs of F = clock*10 - 5. The scene is an animation: `--set
# clock=0.3` (or `render --frames`) gives its other frames, as +K does POV-Ray's.
settings: {assumed_gamma: 1.0}
params:
  F: clock*10 - 5
  G: floor(F)
  H: ceil(F)
  I: int(F)
  J: abs(F)
  Rad: 1/3
  TFudge: [-6, 0, 0.2]
define:
  label:                                  # union { text{...} sphere{...} pigment{...} }
    params: {caption: "''", value: 0, paint: [1, 0, 0], height: 0}
    union:
      - text: {text: {expr: caption}, font: cyrvetic.ttf, depth: 0.1}
        translate: TFudge
      - sphere: {center: "[value, -0.5, 0]", radius: Rad}
    material: {pigment: paint}
    translate: height*y
camera:
  location: [0, 0, -120]
  direction: [0, 0, 12]
  look_at: [0, 0, 0]
lights:
  - {location: [5000, 10000, -20000], color: White}
objects:
  - plane: {normal: z, distance: Rad}
    hollow: true
    material:
      pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*1.2"], [1, [1, 1, 0.8]]]}
    translate: [0, -0.2, 0]
  - label: {caption: 'concat("F=clock*10-5=", format(F, 0, 2))', value: F, paint: [1, 0, 0], height: 4}
  - label: {caption: 'concat("G=floor(F)=", format(G, 0, 2))', value: G, paint: [0, 1, 0], height: 2}
  - label: {caption: 'concat("H=ceil(F)=", format(H, 0, 2))', value: H, paint: [0, 0, 1], height: 0}
  - label: {caption: 'concat("I=int(F)", format(I, 0, 2))', value: I, paint: [0, 1, 1], height: -2}
  - label: {caption: 'concat("J=abs(F)=", format(J, 0, 2))', value: J, paint: [1, 0, 1], height: -4}
