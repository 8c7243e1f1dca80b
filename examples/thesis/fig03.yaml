# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 3: the basic functionality of POV-Ray, a red sphere under one light.
camera: {location: [5, 4, 0], look_at: [0, 0, 0]}
lights:
  - {location: [0, 400, -5], color: White}
objects:
  - sphere: {center: [0, 0, 0], radius: 1}
    material: {pigment: Red}
