# yaml-language-server: $schema=../schemas/scene.schema.json
# Operations over objects: the convex hull of eight spheres (a rounded cube, as
# OpenSCAD's example006 makes it), a Minkowski sum (a thin plate swept over a sphere:
# rounded edges), and a sphere clipped by a plane and bounded by a box.
camera: {location: [0, 4, -7], look_at: [0, 0.6, 0], angle: 48}
lights:
  - {location: [5, 9, -7], color: White}
  - {location: [-6, 4, -4], color: White*0.4, shadowless: true}
environment: {background: [0.12, 0.14, 0.18]}
params: {s: 1.6, r: 0.3}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - hull:
      - repeat: {i: {from: 0, to: 1}, j: {from: 0, to: 1}, k: {from: 0, to: 1}}
        sphere: {center: [r + i*(s - 2*r), r + j*(s - 2*r), r + k*(s - 2*r)], radius: r}
    translate: [-2.8, 0, -0.5]
    material: {pigment: [0.85, 0.35, 0.2], finish: {specular: 0.5, roughness: 0.02}}
  - minkowski:
      - box: {corner1: [-0.8, 0, -0.8], corner2: [0.8, 0.1, 0.8]}
      - sphere: {radius: 0.25}
    translate: [0, 0.25, 0]
    rotate: [0, 30, 0]
    material: {pigment: [0.3, 0.55, 0.85], finish: {specular: 0.5, roughness: 0.02}}
  - sphere: {center: [2.3, 0.9, 0.3], radius: 0.9}
    clipped_by: {plane: {normal: [-0.3, 1, -0.6], distance: 0.9}}
    bounded_by: {box: {corner1: [1.35, -0.05, -0.65], corner2: [3.25, 1.85, 1.25]}}
    material: {pigment: [0.4, 0.8, 0.4], finish: {specular: 0.5, roughness: 0.02}}
