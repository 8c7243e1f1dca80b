# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/lights/parallel_lights.pov (CC-BY 3.0, see the original beside
# this file), translated: the `parallel` light modifier.
settings: {assumed_gamma: 1.0}
camera: {location: [100, 60, 0], direction: z*1, look_at: [0, 20, 0]}
objects:
  - repeat: {I: {from: -20, to: 12, step: 8}}   # #while (I < 20) from -20 by 8
    box: {corner1: [0, 50, I], corner2: [40, 50.5, 3 + I]}
    material: Red
  - plane: {normal: y, distance: 0}
    material: White
  - plane: {normal: x, distance: 0}
    material: White
lights:
  - {location: [20, 70, 0], color: White*1.5, parallel: true, point_at: [10, 0, 20]}
  - {location: [20, 70, 0], color: SteelBlue*.8}
