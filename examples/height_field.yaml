# yaml-language-server: $schema=../schemas/scene.schema.json
# Height fields, POV-Ray's: x and z across [0, 1], y the height in [0, 1]. This one comes
# from a function of x and z sampled on a grid (a PNG gives one with `file:`); meshes
# close it into a solid down to y = 0. Scaled into a landscape, with a lake.
camera: {location: [0, 3.5, -5.5], look_at: [0, 0.4, 0], angle: 50}
lights:
  - {location: [-5, 9, -4], color: White}
environment: {background: [0.55, 0.7, 0.9]}
objects:
  - height_field:
      function: "0.45 + 0.3*sin(6*x)*cos(5*z) + 0.15*sin(17*x + 11*z)"
      resolution: 48
    translate: [-0.5, 0, -0.5]
    scale: [6, 1.4, 6]
    material: {pigment: {pattern: gradient_y, color_map: [[0, [0.2, 0.5, 0.2]], [0.7, [0.5, 0.4, 0.3]], [1, [1, 1, 1]]]}}
  - box: {corner1: [-3, 0, -3], corner2: [3, 0.45, 3]}
    material: {pigment: [0.2, 0.35, 0.6], finish: {specular: 0.6, reflection: 0.2}}
