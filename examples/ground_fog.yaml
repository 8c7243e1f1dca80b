# yaml-language-server: $schema=../schemas/scene.schema.json
# Ground fog with turbulence drifting through a field of columns: a nested
# generator (i, j) of 121 cylinders, each a little taller than the last.
environment:
  background: [0.55, 0.65, 0.85]
  fog:
    type: ground
    distance: 4
    color: [0.9, 0.9, 0.95]
    offset: 0.4
    alt: 0.6
    turbulence: [0.6, 0.3, 0.6]
camera: {location: [0, 2.2, -9], look_at: [0, 0.6, 0]}
lights:
  - {location: [-20, 30, -25], color: White}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: [0.35, 0.45, 0.3]}
  - repeat: {i: {from: -5, to: 5}, j: {from: -5, to: 5}}
    cylinder:
      base: [i*0.8, 0, j*0.8]
      cap: [i*0.8, 0.6 + 0.08*(i + 5) + 0.05*(j + 5), j*0.8]
      radius: 0.12
    material: {pigment: [0.8, 0.6, 0.4], finish: {specular: 0.3}}
