# yaml-language-server: $schema=../schemas/scene.schema.json
# The 3D Lissajous curve of figure 14 inside a mirrored box: six mirror walls
# (a hollow box made by a difference) multiply the curve into the distance.
params: {fx: 1, fy: 4, fz: 2}
settings: {max_trace_level: 12}
camera: {location: [1.6, 0.9, -2.2], look_at: [0, 0, 0], angle: 75}
lights:
  - {location: [1.5, 1.5, -1.5], color: White*0.8}
  - {location: [-1.5, -1, 1.5], color: Pink*0.5}
materials:
  mirror:
    pigment: [0.9, 0.9, 1.0]
    finish: {reflection: 0.85, ambient: 0.02, diffuse: 0.1, specular: 0.6, roughness: 0.02}
objects:
  - difference:
      - box: {corner1: [-2, -2, -3], corner2: [2, 2, 3]}
      - box: {corner1: [-1.9, -1.9, -2.9], corner2: [1.9, 1.9, 2.9]}
    material: mirror
  - repeat: {t: {from: 0, to: 2, step: 0.0005}}
    sphere: {center: [sin(t*pi*fx)*sin(t*pi*2), sin(t*fy*pi), sin(t*fz*pi)], radius: 0.015}
    material: {pigment: "[0.5 + 0.5*sin(t*pi), 0.3, 0.5 + 0.5*cos(t*pi)]", finish: {specular: 0.6}}
