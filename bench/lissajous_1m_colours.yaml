# yaml-language-server: $schema=../schemas/scene.schema.json
# Benchmark scene: bench/lissajous_1m.yaml with a colour that varies along the curve.
params: {fx: 1, fy: 4, fz: 2, n: 1000000}
environment: {background: White}
camera: {location: [5, 1, -3], look_at: [0, 0, 0]}
lights:
  - {location: [5, 10, -5], color: White}
objects:
  - repeat: {i: {from: 0, to: n - 1}}
    sphere:
      center: [sin(2*i/n*pi*fx)*sin(2*i/n*pi*2), sin(2*i/n*fy*pi), sin(2*i/n*fz*pi)]
      radius: 0.002
    material: {pigment: "[i/n, 0.3, 1 - i/n]"}
