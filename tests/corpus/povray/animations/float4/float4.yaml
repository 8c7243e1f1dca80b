# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/animations/float4/float4.pov (CC-BY-SA 3.0, by the POV-Ray Team),
# translated: sqrt, pow, atan2 and degrees on a 3-4-5 triangle, its squares as checkered
# boxes, labels made by concat() and str(x, 1, 2) (gencompile's format(), as OpenSCAD's
# str() has the name str). The intersection with an `inverse` cylinder is a difference.
# At clock 0, B is 0 and POV-Ray's box <0, 0, 0>, <B, B, 1> has no volume: it is drawn
# only where B > 0 (POV-Ray draws nothing of it). The scene is an animation: `--set
# clock=0.3` (or `render --frames`) gives its other frames, as +K does POV-Ray's.
settings: {assumed_gamma: 1.0}
params:
  Rad: 1/6
  A: 4
  B: 3*clock
  C: sqrt(pow(A, 2) + pow(B, 2))
  Angle_b: atan2(B, A)
  b_Degrees: degrees(Angle_b)
define:
  label:                                  # text{ttf Font caption, 0.1, 0 pigment{paint}}
    params: {caption: "''", paint: [1, 0, 0]}
    text: {text: {expr: caption}, font: cyrvetic.ttf, depth: 0.1}
    material: {pigment: paint}
camera:
  location: [0, 0, -140]
  direction: [0, 0, 11]
  look_at: [0, 0, 0]
lights:
  - {location: [5000, 10000, -20000], color: White}
objects:
  - plane: {normal: z, distance: Rad}
    hollow: true
    material:
      pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*1.2"], [1, [1, 1, 0.8]]]}
    translate: [0, -0.2, 0]
  - union:
      - box: {corner1: 0, corner2: "[A, -A, 1]"}
        material:
          pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*0.9"], [1, [1, 0.1, 0]]]}
      - if: B > 0
        then:
          box: {corner1: 0, corner2: "[B, B, 1]"}
          material:
            pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*0.9"], [1, [0.2, 0.1, 0.5]]]}
          translate: x*A
      - box: {corner1: 0, corner2: "[C, C, 1]"}
        material:
          pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*0.9"], [1, [1, 0.6, 0]]]}
        rotate: z*b_Degrees
      - difference:
          - intersection:
              - box: {corner1: 0, corner2: 2}
              - cylinder: {base: -z, cap: z, radius: 2}
          - cylinder: {base: -z, cap: z, radius: 1.75}
        translate: z*0.1
        material: {pigment: "[0.7, 0, 0.7]"}          # Magenta*.7
      - label: {caption: '"A=4"', paint: [1, 0.1, 0]}
        translate: [1, -5, 0]
      - label: {caption: 'concat("B=", format(B, 1, 2))', paint: [0.2, 0.1, 0.5]}
        translate: [4.25, -1.25, 0]
      - label: {caption: '"C=sqrt(pow(A,2)"', paint: [0.1, 0.5, 0]}
        translate: [-9, 2, 0]
      - label: {caption: '"+pow(B,2))"', paint: [0.1, 0.5, 0]}
        translate: [-7, 1, 0]
      - label: {caption: 'concat("C=", format(C, 1, 2))', paint: [1, 0.6, 0]}
        translate: (C + 0.3)*y
        rotate: z*b_Degrees
      - label: {caption: 'concat("b=atan2(B,C)=", format(Angle_b, 1, 2))', paint: [0.7, 0, 0.7]}
        translate: [-9, -1, 0]
      - label: {caption: 'concat("degrees(b)=", format(b_Degrees, 1, 2))', paint: [0.7, 0, 0.7]}
        translate: [-8.5, -2, 0]
    translate: x - y
