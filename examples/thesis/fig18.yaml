# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 18: a 3D Sierpinski pyramid of recursion depth 6 (5^6 = 15625
# pyramids) on a chrome floor, in a sphere of stars.
params: {depth: 6}
settings: {max_trace_level: 25}
camera: {location: [-7, 2, 6], look_at: [0, 2, 0]}
lights:
  - {location: [0, 1, 0], color: Pink}
  - {location: [-20, 20, 0], color: White}
  - {location: [0, 10, 5], color: Pink}
define:
  pyramid:                    # a cube trimmed by four half-spaces: apex (0,1,0)
    difference:
      - box: {corner1: [1, 1, 1], corner2: [-1, 0, -1]}
      - plane: {normal: x - y, distance: -sqrt(2)/2}
      - plane: {normal: -x - y, distance: -sqrt(2)/2}
      - plane: {normal: z - y, distance: -sqrt(2)/2}
      - plane: {normal: -z - y, distance: -sqrt(2)/2}
  sierpinski:
    params: [s, c, n]
    if: n > 0
    then:
      union:
        - sierpinski: {s: s/2, c: c + s/2*y, n: n - 1}
        - sierpinski: {s: s/2, c: c - s/2*(x + z), n: n - 1}
        - sierpinski: {s: s/2, c: c - s/2*(x - z), n: n - 1}
        - sierpinski: {s: s/2, c: c - s/2*(-x + z), n: n - 1}
        - sierpinski: {s: s/2, c: c - s/2*(-x - z), n: n - 1}
    else:
      pyramid:
      scale: s*1.5
      translate: c
objects:
  - sphere: {center: [0, 0, 0], radius: 950}
    material: Starfield1
    name: stars
  - sierpinski: {s: 4, c: [0, 0.5, 0], n: depth}
    scale: [0.8, 1, 0.8]
    material: T_Chrome_5E
    name: pyramid
  - plane: {normal: y, distance: 0.5}
    material: T_Chrome_5E
    name: floor
