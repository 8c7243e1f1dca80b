# yaml-language-server: $schema=../schemas/scene.schema.json
# Implicit surfaces: an isosurface of a torus written as a function of x, y, z, an
# isosurface of a wavy sphere inside a sphere, and the blob of POV-Ray's blob1a.pov
# (two cylinders and a sphere of negative strength).
camera: {location: [0, 5, -9], look_at: [0, 0.7, 0], angle: 50}
lights:
  - {location: [5, 9, -7], color: White}
  - {location: [-6, 4, -4], color: White*0.4, shadowless: true}
environment: {background: [0.12, 0.14, 0.18]}
params: {R: 1, r: 0.35, waves: 6}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - isosurface:
      function: sqrt((sqrt(x^2 + z^2) - R)^2 + y^2) - r
      contained_by: {box: {corner1: [-1.4, -0.4, -1.4], corner2: [1.4, 0.4, 1.4]}}
    rotate: [-50, 0, 0]
    translate: [-3, 1.3, 0]
    material: {pigment: [0.85, 0.35, 0.2], finish: {specular: 0.5, roughness: 0.02}}
  - isosurface:
      function: x*x + y*y + z*z - 1 + 0.08*sin(waves*x)*sin(waves*y)*sin(waves*z)
      contained_by: {sphere: {radius: 1.2}}
      max_gradient: 3
    translate: [0, 1.1, 0]
    material: {pigment: [0.3, 0.55, 0.85], finish: {specular: 0.5, roughness: 0.02}}
  - blob:
      threshold: 0.5
      components:
        - cylinder: {base: [-7, 0, 0], cap: [7, 0, 0], radius: 4, strength: 2}
        - cylinder: {base: [0, 0, -7], cap: [0, 0, 7], radius: 4, strength: 2}
        - sphere: {center: [0, 3, 0], radius: 2.5, strength: -4}
    scale: 0.12
    rotate: [-30, 0, 0]
    translate: [3, 0.9, 0]
    material: {pigment: [0.4, 0.8, 0.4], finish: {specular: 0.5, roughness: 0.02}}
