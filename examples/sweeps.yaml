# yaml-language-server: $schema=../schemas/scene.schema.json
# Sweeps: solids from 2D profiles. OpenSCAD's linear_extrude (a gear-like polygon with a
# hole, and a twisted, tapered star) and rotate_extrude (a ring of an offset square, a
# half-turn of a projection) sweep along and about z, so they are turned upright here;
# POV-Ray's prism, lathe and sor stand along y with their splines kept in the SDL.
camera: {location: [0, 9, -15], look_at: [0, 1.2, 0], angle: 48}
lights:
  - {location: [8, 14, -10], color: White}
  - {location: [-10, 6, -4], color: White*0.35, shadowless: true}
environment: {background: [0.12, 0.14, 0.18]}
define:
  star:                                 # a 2D definition: used only inside profiles
    union:
      - repeat: {k: {from: 0, to: 4}}
        square: {size: [0.5, 1.6], center: true}
        translate: [0, 0.7, 0]
        rotate: [0, 0, 72*k]
      - circle: {radius: 0.55}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - linear_extrude:                     # a plate with a hole
      height: 0.6
      profile:
        difference:
          - polygon:
              points: [[-1.2, -1], [1.2, -1], [1.5, 0], [1.2, 1], [-1.2, 1], [-1.5, 0]]
          - circle: {radius: 0.45}
    rotate: [-90, 0, 0]
    translate: [-4.5, 0, 1.5]
    material: {pigment: [0.85, 0.3, 0.2], finish: {specular: 0.4, roughness: 0.05}}
  - linear_extrude: {height: 2.5, twist: 120, scale: 0.4, slices: 24, profile: {star: }}
    rotate: [-90, 0, 0]
    translate: [-1.5, 0, 1.5]
    material: {pigment: [0.95, 0.75, 0.2], finish: {specular: 0.5, roughness: 0.03}}
  - rotate_extrude:                     # a rounded ring
      profile:
        offset: {r: 0.15, profile: {square: {size: [0.3, 0.5]}}}
        translate: [1.0, 0.15, 0]
    rotate: [-90, 0, 0]
    translate: [1.5, 0, 1.5]
    material: {pigment: [0.3, 0.6, 0.9], finish: {specular: 0.5, roughness: 0.03}}
  - rotate_extrude:                     # half a turn of a sphere's shadow on a base
      angle: 180
      profile:
        union:
          - projection:
              child: {sphere: {center: [1.1, 0.6, 0], radius: 0.5}}
          - slice:                      # a box cut at z = 0: a rectangle
              height: 0
              child: {box: {corner1: [0.5, 0, -1], corner2: [1.7, 0.15, 1]}}
    rotate: [-90, 0, 0]
    translate: [4.5, 0, 1.5]
    material: {pigment: [0.5, 0.8, 0.4]}
  - prism:                              # a frame: two sub-shapes, the inner one a hole
      height1: 0
      height2: 0.5
      spline: linear
      points: [[-1, -0.7], [1, -0.7], [1, 0.7], [-1, 0.7], [-1, -0.7],
               [-0.6, -0.3], [0.6, -0.3], [0.6, 0.3], [-0.6, 0.3], [-0.6, -0.3]]
    translate: [-3.5, 0, -2.5]
    material: {pigment: [0.7, 0.4, 0.8]}
  - lathe:                              # a vase from a cubic spline
      spline: cubic
      points: [[0, 0], [0, 0], [0.8, 0.05], [0.9, 0.8], [0.4, 1.6], [0.6, 2.2], [0, 2.2],
               [0, 2.2]]
    translate: [0, 0, -2.5]
    material: {pigment: [0.9, 0.9, 0.85], finish: {specular: 0.6, roughness: 0.02}}
  - sor:                                # a goblet
      points: [[0, -0.3], [0.6, 0], [0.2, 0.3], [0.12, 1.0], [0.6, 1.5], [0.7, 1.9]]
    translate: [3.5, 0, -2.5]
    material: {pigment: [0.4, 0.9, 0.8], finish: {specular: 0.6, roughness: 0.02}}
