# yaml-language-server: $schema=../schemas/scene.schema.json
# An amplitude-modulated wave (the product of two waves) and, above it, a Lissajous
# figure whose two coordinates are modulated waves themselves. Colour follows t.
params: {carrier: 12, envelope: 1, fx: 3, fy: 2}
environment: {background: White}
camera: {location: [0, 0.4, -4.2], look_at: [0, 0.4, 0]}
lights:
  - {location: [25, 50, -100], color: White}
objects:
  - repeat: {t: {from: -1, to: 1, step: 0.0005}}
    sphere: {center: [1.5*t, 0.4*sin(t*pi*carrier)*cos(t*pi*envelope/2) - 0.9, 0], radius: 0.012}
    material: {pigment: "[0.2, 0.2, 0.8] + (t + 1)/2*[0.7, 0, -0.6]"}
  - repeat: {t: {from: 0, to: 2, step: 0.0002}}
    sphere:
      center: [sin(t*pi*fx)*cos(t*pi*envelope), 0.55 + 0.8*sin(t*pi*fy)*sin(t*pi*carrier/4), 0]
      radius: 0.01
    material: {pigment: "[t/2, 0.2, 1 - t/2]"}
