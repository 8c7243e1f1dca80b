# yaml-language-server: $schema=../schemas/scene.schema.json
# The scene's default texture (POV-Ray's #default): objects that give no material get it,
# and a material's missing parts come from it. A library texture keeps its own finish.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 2.5, -7], look_at: [0, 0.6, 0], angle: 45}
lights:
  - {location: [-5, 8, -6], color: White}
  - {location: [6, 4, -5], color: White*0.3, shadowless: true}
default:
  pigment: {pattern: checker, color_map: [[0, [0.9, 0.85, 0.7]], [1, [0.3, 0.35, 0.5]]], scale: 0.5}
  finish: {ambient: 0.05, diffuse: 0.8, phong: 0.9, phong_size: 80}
  normal: {bumps: 0.25, scale: 0.15}
objects:
  - plane: {normal: y, distance: 0}              # all three parts from the default
  - sphere: {center: [-1.6, 0.7, 0], radius: 0.7}
    material: {pigment: [0.8, 0.2, 0.15]}         # its own pigment; finish and normal by default
  - box: {corner1: [-0.55, 0, -0.55], corner2: [0.55, 1.1, 0.55]}
    rotate: [0, 30, 0]
    material: {finish: {specular: 0.6, roughness: 0.01}}   # its own finish, whole
  - sphere: {center: [1.6, 0.7, 0], radius: 0.7}
    material: T_Gold_3C                           # a library texture: its own finish
