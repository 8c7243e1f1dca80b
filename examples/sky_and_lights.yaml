# yaml-language-server: $schema=../schemas/scene.schema.json
# The environment and the lights: a sky_sphere of two pigment layers, a rainbow, a layer
# of ground fog with turbulence, a parallel light (the sun), a cylinder light, and a
# fading spotlight that looks like a small lamp; the camera's right follows the image
# (image_width/image_height, kept in the SDL).
settings: {assumed_gamma: 1.0}
camera:
  location: [0, 1.6, -9]
  look_at: [0, 1.8, 0]
  angle: 60
  right: x*image_width/image_height
environment:
  sky_sphere:
    - {pattern: gradient_y, color_map: [[0, [0.85, 0.9, 1]], [0.3, [0.35, 0.55, 0.9]], [1, [0.1, 0.2, 0.6]]]}
    - {pattern: bozo, turbulence: 0.4, color_map: [[0, [1, 1, 1, 0, 0.1]], [0.5, [1, 1, 1, 0, 1]], [1, [1, 1, 1, 0, 1]]],
       scale: [0.3, 0.06, 0.3]}
  rainbow:
    direction: [0.1, -0.25, 1]
    angle: 42.5
    width: 5
    distance: 1000
    jitter: 0.01
    color_map:
      - [0.0, [1.0, 0.5, 1.0, 1.0]]
      - [0.1, [1.0, 0.5, 1.0, 0.8]]
      - [0.21, [0.5, 0.5, 1.0, 0.8]]
      - [0.36, [0.2, 0.2, 1.0, 0.8]]
      - [0.5, [0.2, 1.0, 0.2, 0.8]]
      - [0.64, [1.0, 1.0, 0.2, 0.8]]
      - [0.78, [1.0, 0.5, 0.2, 0.8]]
      - [0.9, [1.0, 0.2, 0.2, 0.8]]
      - [1.0, [1.0, 0.2, 0.2, 1.0]]
  fog: {type: ground, distance: 6, color: [0.85, 0.88, 0.95], offset: 0, alt: 0.3,
        turbulence: [0.3, 0.1, 0.3], octaves: 4, omega: 0.5, lambda: 2}
lights:
  - {location: [30, 40, -20], color: [1, 0.95, 0.85], parallel: true, point_at: [0, 0, 0]}
  - location: [3, 4, -2]
    color: [0.6, 1.2, 2.0]
    spotlight: {point_at: [3, 0, 1], radius: 0.7, falloff: 0.9, tightness: 0, cylinder: true}
  - location: [-3, 2.5, -1.5]
    color: [1.5, 0.7, 0.3]
    spotlight: {point_at: [-2.5, 0, 0], radius: 25, falloff: 40}
    fade_distance: 2
    fade_power: 2
    looks_like:
      sphere: {radius: 0.12}
      material: {pigment: [1, 0.8, 0.5], finish: {ambient: 1, diffuse: 0}}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: [0.35, 0.5, 0.3], finish: {diffuse: 0.7}}
  - box: {corner1: [-0.6, 0, -0.6], corner2: [0.6, 2.4, 0.6]}
    rotate: [0, 30, 0]
    material: {pigment: [0.8, 0.75, 0.7], finish: {phong: 0.4, phong_size: 30}}
  - sphere: {center: [-2.5, 0.5, 0], radius: 0.5}
    material: {pigment: White}
  - cylinder: {base: [3, 0, 1], cap: [3, 0.8, 1], radius: 0.5}
    material: {pigment: White, finish: {specular: 0.4, roughness: 0.05}}
