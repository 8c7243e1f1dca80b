# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/blob1c.pov (CC-BY 3.0; by Alexander Enzmann, modified by
# Dieter Bayer), translated: a blob sphere and three crossed cylinders.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 5, -5], look_at: [0, 0, 0], angle: 58}
environment: {background: [0.03, 0.03, 0.03]}
lights:
  - {location: [-20, 30, -25], color: [0.6, 0.6, 0.6]}
  - {location: [20, 30, -25], color: [0.6, 0.6, 0.6]}
objects:
  - blob:
      threshold: 0.5
      components:
        - sphere: {center: [-2, 0, 0], radius: 1, strength: 2}
        - cylinder: {base: [-2, 0, 0], cap: [2, 0, 0], radius: 0.5, strength: 1}
        - cylinder: {base: [0, 0, -2], cap: [0, 0, 2], radius: 0.5, strength: 1}
        - cylinder: {base: [0, -2, 0], cap: [0, 2, 0], radius: 0.5, strength: 1}
    material:
      pigment: [0.8, 0, 0]
      finish: {ambient: 0.1, diffuse: 0.7, phong: 1}
    scale: 1.1
    rotate: [0, 20, 0]
