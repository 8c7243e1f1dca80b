# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/blob1a.pov (CC-BY 3.0; by Alexander Enzmann, modified by
# Dieter Bayer), translated:
# a blob of two cylinders and a sphere of negative strength.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 8, -15], look_at: [0, 0, 0], angle: 46}
lights:
  - {location: [10, 30, -20], color: [1, 1, 1]}
environment: {background: [0.02, 0.02, 0.02]}
objects:
  - blob:
      threshold: 0.5
      components:
        - cylinder: {base: [-7, 0, 0], cap: [7, 0, 0], radius: 4, strength: 2}
        - cylinder: {base: [0, 0, -7], cap: [0, 0, 7], radius: 4, strength: 2}
        - sphere: {center: [0, 3, 0], radius: 2.5, strength: -4}
    material:
      pigment: [1, 0, 0]
      finish: {ambient: 0.1, diffuse: 0.7, phong: 1}
    rotate: [-30, 0, 0]
