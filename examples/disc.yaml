# yaml-language-server: $schema=../schemas/scene.schema.json
# Discs: POV-Ray's infinitely thin disc, with a centre, a normal, a radius and an
# optional hole. A stack of coins from a generator (each its own radius and tilt),
# a washer (a disc with a hole) and a target of rings on the wall.
camera: {location: [0, 3, -6], look_at: [0, 0.8, 0], angle: 50}
lights:
  - {location: [5, 8, -6], color: White}
  - {location: [-6, 4, -3], color: White*0.4, shadowless: true}
environment: {background: [0.12, 0.14, 0.18]}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - repeat: {k: {from: 0, to: 11}}
    disc:
      center: [-1.6, 0.02 + 0.09*k, 0]
      normal: [0.04*sin(k*1.7), 1, 0.04*cos(k*2.3)]
      radius: 0.6 - 0.02*k
    material: T_Brass_3C
  - disc: {center: [0.4, 0.8, 0.5], normal: [0, 0.6, -1], radius: 0.7, hole_radius: 0.3}
    material: {pigment: [0.7, 0.72, 0.75], finish: {specular: 0.6, roughness: 0.02, reflection: 0.2}}
  - repeat: {r: {from: 1, to: 4}}
    disc: {center: [2.2, 1.4, 1.5], normal: z, radius: 0.25*r, hole_radius: 0.25*r - 0.125}
    material: {pigment: "[r % 2, 0.1, 1 - r % 2]"}
  - box: {corner1: [1.9, 0, -0.3], corner2: [2.5, 0.6, 0.3]}
    material: {pigment: [0.3, 0.5, 0.3]}
