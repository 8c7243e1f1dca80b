# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 22: the Wada spheres through a fisheye lens, under a self-lit sky
# plane of bozo clouds.
params: {s: 2, r: s*sqrt(3/4)}
settings: {max_trace_level: 256}
camera:
  type: fisheye
  location: [0, -1, 0]
  look_at: [0, 0, -0.01]
  rotate: [0, 60, 0]
  angle: 60
lights:
  - {location: [0, -10, 0], color: White*0.6}
  - {location: [0, -100, 0], color: White*0.6}
  - {location: [0, 2*r, 10], color: Pink}
  - {location: [-2*r, 2*r, 1], color: Cyan}
  - {location: [2*r, 2*r, 1], color: White}
default: {finish: F_MetalE}
materials:
  sky:
    pigment:
      pattern: bozo
      turbulence: 0.92
      color_map:
        - [0.00, "[0.25, 0.35, 1.0]*0.7"]
        - [0.50, "[0.25, 0.35, 1.0]*0.7"]
        - [0.70, [1, 1, 1]]
        - [0.85, [0.25, 0.25, 0.25]]
        - [1.00, [0.5, 0.5, 0.5]]
      scale: "[1, 1, 1.5]*2.5"
    finish: {ambient: 1, diffuse: 0}
objects:
  - plane: {normal: y, distance: 10}
    hollow: true
    material: sky
    scale: 100
  - union:
      - sphere: {center: [s*sqrt(3/4), 0, s/2], radius: r}
        material: {pigment: Green}
      - sphere: {center: [-s*sqrt(3/4), 0, s/2], radius: r}
        material: {pigment: Yellow}
      - sphere: {center: [0, 0, -s], radius: r}
        material: {pigment: Blue}
      - sphere: {center: [0, 2*r*sqrt(2/3), 0], radius: r}
        material: {pigment: Red}
    no_shadow: true
