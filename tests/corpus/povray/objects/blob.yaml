# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/blob.pov (CC-BY 3.0; by Alexander Enzmann), translated:
# a blob of three spheres in the old `component strength, radius, <center>` syntax.
# The camera's direction <0, 0, 1.7> with right 4/3 is a horizontal angle of
# 2*atan(2/3/1.7) degrees.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 0, -5], look_at: [0, 0, 0], angle: degrees(2*atan(2/3/1.7))}
environment: {background: [0.02, 0.02, 0.02]}
lights:
  - {location: [-15, 30, -25], color: [1, 1, 1]}
  - {location: [15, 30, -25], color: [1, 1, 1]}
objects:
  - blob:
      threshold: 0.6
      components:
        - sphere: {center: [0.75, 0, 0], radius: 1, strength: 1}
        - sphere: {center: [-0.375, 0.64952, 0], radius: 1, strength: 1}
        - sphere: {center: [-0.375, -0.64952, 0], radius: 1, strength: 1}
    material:
      pigment: [0.7, 0, 0.05]
      finish: {ambient: 0.1, diffuse: 0.7, phong: 1}
    rotate: [0, 30, 0]
