# yaml-language-server: $schema=../schemas/scene.schema.json
# A room lit by radiosity: colour bleeds from the red and green walls onto the
# spheres. The Radiosity_Normal preset of rad_def.inc, with one value changed.
settings:
  assumed_gamma: 1.0
  ambient_light: [0, 0, 0]
  radiosity: {preset: Radiosity_Normal, count: 120, brightness: 1.2}
camera: {location: [0, 1.5, -4.5], look_at: [0, 1.2, 0], angle: 60}
lights:
  - {location: [0, 2.8, -1], color: White*0.8}
materials:
  wall: {pigment: [0.8, 0.8, 0.8], finish: {ambient: 0, diffuse: 0.8}}
objects:
  - box: {corner1: [-2, 0, -5], corner2: [2, 3, 2]}
    hollow: true
    material: wall
  - box: {corner1: [-2.01, 0, -5], corner2: [-1.99, 3, 2]}
    material: {pigment: [0.8, 0.1, 0.1], finish: {ambient: 0, diffuse: 0.8}}
  - box: {corner1: [1.99, 0, -5], corner2: [2.01, 3, 2]}
    material: {pigment: [0.1, 0.7, 0.1], finish: {ambient: 0, diffuse: 0.8}}
  - sphere: {center: [-0.7, 0.6, 0.3], radius: 0.6}
    material: {pigment: White, finish: {ambient: 0, diffuse: 0.8}}
  - sphere: {center: [0.8, 0.45, -0.5], radius: 0.45}
    material: T_Chrome_5E
