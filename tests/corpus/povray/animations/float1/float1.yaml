# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/animations/float1/float1.pov (CC-BY-SA 3.0, by the POV-Ray Team),
# translated: five labels made by concat() and str(x, 0, 2) (gencompile's format(), as
# OpenSCAD's str() has the name str), each with a sphere at Fudge times the value it
# prints, for A = clock, sin, cos, min and max. The scene is an animation: `--set
# clock=0.3` (or `render --frames`) gives its other frames, as +K does POV-Ray's.
settings: {assumed_gamma: 1.0}
params:
  A: clock
  B: sin(radians(A*360))
  C: cos(radians(A*360))
  D: min(B, C)
  E: max(B, C)
  Rad: 1/3
  Fudge: 3.5
  TFudge: [-6.25, 0, 0.2]
define:
  label:                                  # union { text{...} sphere{...} pigment{...} }
    params: {caption: "''", value: 0, paint: [1, 0, 0], height: 0}
    union:
      - text: {text: {expr: caption}, font: cyrvetic.ttf, depth: 0.1}
        translate: TFudge
      - sphere: {center: "[value*Fudge, -0.5, 0]", radius: Rad}
    material: {pigment: paint}
    translate: height*y
camera:
  location: [0, 0, -120]
  right: x*image_width/image_height
  direction: [0, 0, 12]
  look_at: [0, 0, 0]
lights:
  - {location: [5000, 10000, -20000], color: White}
objects:
  - plane: {normal: z, distance: Rad}
    hollow: true
    material:
      pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*1.2"], [1, [1, 1, 0.8]]],
                scale: "[Fudge, 1, 1]"}
    translate: [0, -0.2, 0]
  - label: {caption: 'concat("A=clock=", format(A, 0, 2))', value: A,
            paint: [1, 0.1, 0], height: 4}
  - label: {caption: 'concat("B=sin(radians(A*360)=", format(B, 0, 2))', value: B,
            paint: [0.3, 0.9, 0], height: 2}
  - label: {caption: 'concat("C=cos(radians(A*360)=", format(C, 0, 2))', value: C,
            paint: [0, 0, 1], height: 0}      # Blue
  - label: {caption: 'concat("D=min(B,C)=", format(D, 0, 2))', value: D,
            paint: [0, 1, 1], height: -2}     # Cyan
  - label: {caption: 'concat("E=max(B,C)=", format(E, 0, 2))', value: E,
            paint: [1, 0, 1], height: -4}     # Magenta
