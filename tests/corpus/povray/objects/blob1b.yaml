# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/blob1b.pov (CC-BY 3.0; by Alexander Enzmann, modified by
# Dieter Bayer), translated: seven blob cylinders side by side and four spheres on them.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 8, -10], look_at: [0, 0, -1], angle: 46}
lights:
  - {location: [20, 30, -20], color: [1, 1, 1]}
objects:
  - blob:
      threshold: 0.5
      components:
        - cylinder: {base: [-7, 0, -3], cap: [7, 0, -3], radius: 0.8, strength: 1}
        - cylinder: {base: [-7, 0, -2], cap: [7, 0, -2], radius: 0.8, strength: 1}
        - cylinder: {base: [-7, 0, -1], cap: [7, 0, -1], radius: 0.8, strength: 1}
        - cylinder: {base: [-7, 0, 0], cap: [7, 0, 0], radius: 0.8, strength: 1}
        - cylinder: {base: [-7, 0, 1], cap: [7, 0, 1], radius: 0.8, strength: 1}
        - cylinder: {base: [-7, 0, 2], cap: [7, 0, 2], radius: 0.8, strength: 1}
        - cylinder: {base: [-7, 0, 3], cap: [7, 0, 3], radius: 0.8, strength: 1}
        - sphere: {center: [-1, 1, 1], radius: 1.5, strength: 1}
        - sphere: {center: [1, 1, 1], radius: 1.5, strength: 1}
        - sphere: {center: [-1, 1, -1], radius: 1.5, strength: 1}
        - sphere: {center: [1, 1, -1], radius: 1.5, strength: 1}
    scale: [1, 1, 1.5]
    material:
      pigment: [1, 0, 0]
      finish: {ambient: 0.1, diffuse: 0.7, phong: 1}
