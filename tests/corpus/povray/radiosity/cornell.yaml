# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/radiosity/cornell.pov (by Kari Kivisalo; CC-BY 3.0, see the
# original beside this file), translated: the Cornell box of triangles under radiosity,
# lit by a 3x3 grid of area spotlights (the #while loop written out: each light_source
# {SubPatch translate ...} moves the location and the point_at).
settings:
  assumed_gamma: 1.0
  radiosity: {pretrace_start: 0.04, pretrace_end: 0.01, count: 200, recursion_limit: 3,
              nearest_count: 10, error_bound: 0.5}
params:
  N: 3                # divisions per side
  DX: 13/N            # dimensions of sub patches
  DZ: 10.5/N
  LightColor: [1, 0.67, 0.21]
materials:
  Finish: {finish: {diffuse: 0.75, ambient: 0}}
  White: {base: Finish, pigment: [1, 1, 1]}
  Red: {base: Finish, pigment: [0.57, 0.025, 0.025]}
  Green: {base: Finish, pigment: [0.025, 0.236, 0.025]}
lights:
  - location: [27.8 + 0*DX-(13-DX)/2, 54.88, 27.95 + 0*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 0*DX-(13-DX)/2, 0, 27.95 + 0*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 0*DX-(13-DX)/2, 54.88, 27.95 + 1*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 0*DX-(13-DX)/2, 0, 27.95 + 1*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 0*DX-(13-DX)/2, 54.88, 27.95 + 2*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 0*DX-(13-DX)/2, 0, 27.95 + 2*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 1*DX-(13-DX)/2, 54.88, 27.95 + 0*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 1*DX-(13-DX)/2, 0, 27.95 + 0*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 1*DX-(13-DX)/2, 54.88, 27.95 + 1*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 1*DX-(13-DX)/2, 0, 27.95 + 1*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 1*DX-(13-DX)/2, 54.88, 27.95 + 2*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 1*DX-(13-DX)/2, 0, 27.95 + 2*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 2*DX-(13-DX)/2, 54.88, 27.95 + 0*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 2*DX-(13-DX)/2, 0, 27.95 + 0*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 2*DX-(13-DX)/2, 54.88, 27.95 + 1*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 2*DX-(13-DX)/2, 0, 27.95 + 1*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
  - location: [27.8 + 2*DX-(13-DX)/2, 54.88, 27.95 + 2*DZ-(10.5-DZ)/2]
    color: LightColor*7
    area_light: {axis1: [DX, 0, 0], axis2: [0, 0, DZ], size1: 4, size2: 4, jitter: true, adaptive: 0}
    spotlight: {radius: -90, falloff: 90, tightness: 1, point_at: [27.8 + 2*DX-(13-DX)/2, 0, 27.95 + 2*DZ-(10.5-DZ)/2]}   # cosine falloff
    fade_power: 2
    fade_distance: (DX+DZ)/2
camera:
  location: [27.8, 27.3, -80.0]
  direction: [0, 0, 1]
  up: [0, 1, 0]
  right: [-1, 0, 0]
  angle: 39.5
objects:
  - box: {corner1: [21.3, 54.87, 33.2], corner2: [34.3, 54.88, 22.7]}   # the light patch
    no_shadow: true
    material: {pigment: [1, 1, 1], finish: {ambient: 0.78, diffuse: 0}}
  - union:
      # Floor
      - triangle: {corner1: [55.28, 0, 0], corner2: [0, 0, 0], corner3: [0, 0, 55.92]}
      - triangle: {corner1: [55.28, 0, 0], corner2: [0, 0, 55.92], corner3: [54.96, 0, 55.92]}
      # Ceiling
      - triangle: {corner1: [55.6, 54.88, 0], corner2: [55.6, 54.88, 55.92], corner3: [0, 54.88, 55.92]}
      - triangle: {corner1: [55.6, 54.88, 0], corner2: [0, 54.88, 55.92], corner3: [0, 54.88, 0]}
      # Back wall
      - triangle: {corner1: [0, 54.88, 55.92], corner2: [55.6, 54.88, 55.92], corner3: [54.96, 0, 55.92]}
      - triangle: {corner1: [0, 54.88, 55.92], corner2: [54.96, 0, 55.92], corner3: [0, 0, 55.92]}
    material: White
  - union:
      # Right wall
      - triangle: {corner1: [0, 54.88, 0], corner2: [0, 54.88, 55.92], corner3: [0, 0, 55.92]}
      - triangle: {corner1: [0, 54.88, 0], corner2: [0, 0, 55.92], corner3: [0, 0, 0]}
    material: Green
  - union:
      # Left wall
      - triangle: {corner1: [55.28, 0, 0], corner2: [54.96, 0, 55.92], corner3: [55.6, 54.88, 55.92]}
      - triangle: {corner1: [55.28, 0, 0], corner2: [55.6, 54.88, 55.92], corner3: [55.6, 54.88, 0]}
    material: Red
  - union:
      # Short block
      - triangle: {corner1: [13, 16.5, 6.5], corner2: [8.2, 16.5, 22.5], corner3: [24, 16.5, 27.2]}
      - triangle: {corner1: [13, 16.5, 6.5], corner2: [24, 16.5, 27.2], corner3: [29, 16.5, 11.4]}
      - triangle: {corner1: [29, 0, 11.4], corner2: [29, 16.5, 11.4], corner3: [24, 16.5, 27.2]}
      - triangle: {corner1: [29, 0, 11.4], corner2: [24, 16.5, 27.2], corner3: [24, 0, 27.2]}
      - triangle: {corner1: [13, 0, 6.5], corner2: [13, 16.5, 6.5], corner3: [29, 16.5, 11.4]}
      - triangle: {corner1: [13, 0, 6.5], corner2: [29, 16.5, 11.4], corner3: [29, 0, 11.4]}
      - triangle: {corner1: [8.2, 0, 22.5], corner2: [8.2, 16.5, 22.5], corner3: [13, 16.5, 6.5]}
      - triangle: {corner1: [8.2, 0, 22.5], corner2: [13, 16.5, 6.5], corner3: [13, 0, 6.5]}
      - triangle: {corner1: [24, 0, 27.2], corner2: [24, 16.5, 27.2], corner3: [8.2, 16.5, 22.5]}
      - triangle: {corner1: [24, 0, 27.2], corner2: [8.2, 16.5, 22.5], corner3: [8.2, 0, 22.5]}
    material: White
  - union:
      # Tall block
      - triangle: {corner1: [42.3, 33, 24.7], corner2: [26.5, 33, 29.6], corner3: [31.4, 33, 45.6]}
      - triangle: {corner1: [42.3, 33, 24.7], corner2: [31.4, 33, 45.6], corner3: [47.2, 33, 40.6]}
      - triangle: {corner1: [42.3, 0, 24.7], corner2: [42.3, 33, 24.7], corner3: [47.2, 33, 40.6]}
      - triangle: {corner1: [42.3, 0, 24.7], corner2: [47.2, 33, 40.6], corner3: [47.2, 0, 40.6]}
      - triangle: {corner1: [47.2, 0, 40.6], corner2: [47.2, 33, 40.6], corner3: [31.4, 33, 45.6]}
      - triangle: {corner1: [47.2, 0, 40.6], corner2: [31.4, 33, 45.6], corner3: [31.4, 0, 45.6]}
      - triangle: {corner1: [31.4, 0, 45.6], corner2: [31.4, 33, 45.6], corner3: [26.5, 33, 29.6]}
      - triangle: {corner1: [31.4, 0, 45.6], corner2: [26.5, 33, 29.6], corner3: [26.5, 0, 29.6]}
      - triangle: {corner1: [26.5, 0, 29.6], corner2: [26.5, 33, 29.6], corner3: [42.3, 33, 24.7]}
      - triangle: {corner1: [26.5, 0, 29.6], corner2: [42.3, 33, 24.7], corner3: [42.3, 0, 24.7]}
    material: White
