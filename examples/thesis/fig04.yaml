# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 4: CSG. The chrome "egb" part (merge, intersection with an open
# cylinder, difference of twelve boxes and two unions) in a corner of chrome planes,
# lit by three coloured spotlights.
camera: {location: [40, 40, -70], look_at: [0, 0, 0]}
lights:
  - {location: [5, 4000, -3000], color: White}
  - location: [100, 15, -15]
    color: Cyan
    spotlight: {radius: 4, falloff: 7, point_at: [20, 15, -15]}
  - location: [15, 100, -15]
    color: Magenta
    spotlight: {radius: 4, falloff: 7, point_at: [15, 20, -15]}
  - location: [15, 15, -100]
    color: White
    spotlight: {radius: 4, falloff: 7, point_at: [15, 15, -20]}

define:
  basicObject:
    box: {corner1: [20, 20, -10], corner2: [10, 10, -20]}
  createB:
    merge:
      - basicObject:
      - cylinder: {base: [19.5, 20, -12.5], cap: [19.5, 10, -12.5], radius: 2.5}
      - cylinder: {base: [19.5, 20, -12.5], cap: [19.5, 10, -12.5], radius: 2.5}
        translate: [0, 0, -5]
  neu:
    intersection:
      - createB:
      - cylinder: {base: [8, 15, -15], cap: [22, 15, -15], radius: 6, open: true}
  slot:                       # the union subtracted twice, at two depths
    params: [dz]
    union:
      - box: {corner1: [19, 21, -12], corner2: [12, 9, -14]}
      - cylinder: {base: [19, 21, -13], cap: [19, 9, -13], radius: 1}
    translate: [0, 0, dz]
  fertig:
    difference:
      - neu:
      - box: {corner1: [22, -20, -10], corner2: [8, 10.5, -20]}
      - box: {corner1: [22, 19.5, -10], corner2: [8, 30.5, -20]}
      - box: {corner1: [22, 13, -8], corner2: [12, 12, -22]}
      - box: {corner1: [22, 21, -22], corner2: [9, 9, -19.5]}
      - box: {corner1: [22, 21, -10.5], corner2: [9, 9, -9.5]}
      - box: {corner1: [23, 18, -12], corner2: [9, 16, -18]}
      - box: {corner1: [23, 18, -12], corner2: [9, 16, -18]}
        translate: [0, -4, 0]
      - box: {corner1: [23, 18, -18], corner2: [9, 16, -15]}
        translate: [0, -2, 0]
      - box: {corner1: [23, 18, -9], corner2: [9, 16, -18]}
        translate: [0, -0.5, 0]
      - box: {corner1: [23, 18, -9], corner2: [12, 16, -21]}
      - box: {corner1: [23, 18, -9], corner2: [12, 16, -21]}
        translate: [0, -3.9, 0]
      - box: {corner1: [23, 18, -9], corner2: [18, 16, -21]}
        translate: [0, -2, 0]
      - slot: {dz: 0.5}
      - slot: {dz: -4.5}

objects:
  - plane: {normal: x, distance: 0}
    material: Chrome_Metal
  - plane: {normal: y, distance: 0}
    material: Chrome_Metal
  - plane: {normal: z, distance: 0}
    material: Chrome_Metal
  - fertig:
    material: Chrome_Metal
    name: egb_part
