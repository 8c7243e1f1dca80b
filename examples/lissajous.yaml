# yaml-language-server: $schema=../schemas/scene.schema.json
# The thesis' series of 2D Lissajous figures from one file: each variant is a --set.
#   gencompile render lissajous.yaml --set fx=1 --set fy=4 --set phase=150   (figure 11.1)
#   gencompile render lissajous.yaml --set fx=3 --set fy=2 --set phase=90
#   gencompile render lissajous.yaml --set fx=3 --set fy=4 --set phase=0
#   gencompile render lissajous.yaml --set fx=5 --set fy=4 --set phase=45
#   gencompile render lissajous.yaml --set fx=1 --set fy=2 --set phase=30
#   gencompile render lissajous.yaml --set fx=5 --set fy=6 --set phase=60
# In `gencompile preview lissajous.yaml` the params with a range are sliders.
params:
  fx: {value: 3, min: 1, max: 8, step: 1}
  fy: {value: 2, min: 1, max: 8, step: 1}
  phase: {value: 90, min: 0, max: 360, step: 15}
  steps: 20000
environment: {background: White}
camera: {location: [0, 0, -3], look_at: [0, 0, 0]}
lights:
  - {location: [25, 50, -100], color: White}
objects:
  - plane: {normal: y, distance: -1.1}
    material: {pigment: Red}
  - repeat: {t: {from: 0, to: 2, count: steps + 1}}
    sphere:
      center: [sin(t*pi*fx + radians(phase)), sin(t*fy*pi), 0]
      radius: 0.01
    material: {pigment: Black}
