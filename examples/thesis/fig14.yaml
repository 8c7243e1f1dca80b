# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 14: a 3D Lissajous curve (1:4:2) of 20001 spheres, with 201 cones
# from the curve to the centre, in a corner of chrome planes.
params: {fx: 1, fy: 4, fz: 2}
environment: {background: White}
settings: {max_trace_level: 20}
camera: {location: [5, 1, -3], look_at: [1, 0, 0]}
lights:
  - {location: [5, 10, -5], color: White}
define:
  curve:                      # a point of the curve at parameter t
    params: [t]
    sphere: {center: [sin(t*pi*fx)*sin(t*pi*2), sin(t*fy*pi), sin(t*fz*pi)], radius: 0.01}
objects:
  - plane: {normal: x, distance: -4}
    material: Chrome_Metal
  - plane: {normal: y, distance: -2}
    material: {base: Chrome_Metal, pigment: Red}
  - plane: {normal: z, distance: 2}
    material: Chrome_Metal
  - union:
      - repeat: {t: {from: 0, to: 2, step: 0.0001}}
        curve: {t: t}
        material: {pigment: Black}
      - repeat: {c: {from: 0, to: 2, step: 0.01}}
        cone:
          base: [sin(c*pi*fx)*sin(c*pi*2), sin(c*fy*pi), sin(c*fz*pi)]
          base_radius: 0
          cap: [0, 0.1, 0]
          cap_radius: 0.01
        material: {pigment: Red}
