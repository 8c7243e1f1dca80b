# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 10: a sinusoid of 2001 small black spheres over a red floor.
# (The thesis' `#declare Sinusoid = #while ...` draws the curve at z = 0 plus one
# stray sphere; this is the intended curve.)
params: {freq: 1}
environment: {background: White}
camera: {location: [1, 0, -3], look_at: [1, 0, 0]}
lights:
  - {location: [25, 50, -100], color: White}
objects:
  - plane: {normal: y, distance: -1.1}
    material: {pigment: Red}
  - repeat: {r: {from: 0, to: 2, step: 0.001}}
    sphere: {center: [r, sin(r*freq*pi), 0], radius: 0.01}
    material: {pigment: Black}
