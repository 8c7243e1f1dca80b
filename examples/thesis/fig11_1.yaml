# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 11: Lissajous figures of 20001 spheres, x = sin(t*pi*fx + phase),
# y = sin(t*pi*fy). The thesis draws six variants from this one file:
#   gencompile fig11_1.yaml --set fx=3 --set fy=2 --set phase=90
params: {fx: 1, fy: 4, phase: 150}
environment: {background: White}
camera: {location: [0, 0, -3], look_at: [0, 0, 0]}
lights:
  - {location: [25, 50, -100], color: White}
objects:
  - plane: {normal: y, distance: -1.1}
    material: {pigment: Red}
  - repeat: {t: {from: 0, to: 2, step: 0.0001}}
    sphere:
      center: [sin(t*pi*fx + radians(phase)), sin(t*fy*pi), 0]
      radius: 0.01
    material: {pigment: Black}
