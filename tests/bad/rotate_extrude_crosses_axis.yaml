camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - rotate_extrude:
      profile:
        square: {size: [2, 1]}
        translate: [-1, 0, 0]
