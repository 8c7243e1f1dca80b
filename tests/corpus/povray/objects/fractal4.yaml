# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/fractal4.pov (CC-BY 3.0, see the original beside this
# file), translated: a hypercomplex Julia fractal, seen with a camera whose sky is z.
settings: {assumed_gamma: 1.0}
objects:
  - julia_fractal: {parameter: [-.745, 0, .113, .05], max_iteration: 9, precision: 20,
                    algebra: hypercomplex}
    material: {pigment: [.9*0.4, .5*0.4, .6*0.4], finish: {phong: .9, phong_size: 20}}
    scale: [1, 2, 1]
    rotate: [135, -30, 0]
environment: {background: [1, 1, 1]}
lights:
  - {location: [4, 3.99, 10], color: [.9, .95, .9]}
camera:
  location: [0, 3.0, 2]
  up: [0, 1.4, 0]
  right: x*image_width/image_height
  sky: [0, 0, 1]
  angle: 50
  look_at: [0, 0, 0]
