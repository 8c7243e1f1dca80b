# yaml-language-server: $schema=../schemas/scene.schema.json
# POV-Ray's julia_fractal: 3D slices of 4D Julia sets. Left, a quaternion set (z^2 + c)
# cut by a box to show its inside; right, a hypercomplex one. SDL writes POV-Ray's own
# object; the mesh targets get the level set of the same escape test.
camera: {location: [0, 2.2, -5.5], look_at: [0, 0, 0], angle: 45}
lights:
  - {location: [4, 8, -6], color: White}
  - {location: [-5, 3, -4], color: White*0.4, shadowless: true}
environment: {background: [0.12, 0.12, 0.15]}
objects:
  - difference:
      - julia_fractal: {parameter: [-0.083, 0, -0.83, -0.025], max_iteration: 8, precision: 30}
        rotate: [0, 30, 0]
      - box: {corner1: [-2, 0.3, -2], corner2: [0, 2, 0]}
    scale: 0.8
    translate: [-1.4, 0, 0]
    material: {pigment: [0.9, 0.55, 0.3], finish: {phong: 0.6, phong_size: 40}}
  - julia_fractal: {parameter: [-0.745, 0, 0.113, 0.05], algebra: hypercomplex,
                    max_iteration: 9}
    rotate: [135, -30, 0]
    translate: [1.3, 0, 0]
    material: {pigment: [0.35, 0.6, 0.9], finish: {phong: 0.6, phong_size: 40}}
