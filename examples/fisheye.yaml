# yaml-language-server: $schema=../schemas/scene.schema.json
# A fisheye view from the middle of a ring of rings: a nested generator of
# 24 x 12 spheres on a torus, coloured by position.
params: {ring: 24, tube: 12}
environment: {background: [0.05, 0.05, 0.1]}
camera: {type: fisheye, location: [0, 0.2, 0], look_at: [0, 0.2, 1], angle: 180}
lights:
  - {location: [0, 5, 0], color: White}
  - {location: [0, -5, 0], color: White*0.4}
objects:
  - repeat: {a: {from: 0, to: ring - 1}, b: {from: 0, to: tube - 1}}
    sphere:
      center: "[cos(2*pi*a/ring)*(3 + cos(2*pi*b/tube)), sin(2*pi*b/tube), sin(2*pi*a/ring)*(3 + cos(2*pi*b/tube))]"
      radius: 0.22
    material: {pigment: "[0.5 + 0.5*cos(2*pi*a/ring), 0.5 + 0.5*sin(2*pi*b/tube), 0.6]", finish: {phong: 0.8}}
  - torus: {major: 3, minor: 0.3}
    material: {base: Chrome_Metal, pigment: Gold}
