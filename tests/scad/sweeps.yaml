# The sweeps of tests/scad/sweeps.scad in gencompile, written in its z-up frame and
# swapped into gencompile's frame by the matrix (tests/test_sweeps.py compares them).
objects:
  - union:
    - linear_extrude:
        height: 10
        twist: 150
        scale: [0.5, 1.5]
        slices: 12
        profile:
          difference:
            - square: {size: [6, 4], center: true}
            - circle: {radius: 1}
              translate: [1, 0, 0]
    - linear_extrude:
        height: 8
        twist: -80
        profile: {polygon: {points: [[0, 0], [5, 0], [5, 1], [1, 1], [1, 4], [0, 4]]}}
      translate: [20, 0, 0]
    - rotate_extrude:
        angle: 135
        profile: {square: {size: [2, 3]}, translate: [3, 0, 0]}
      translate: [0, 20, 0]
    - rotate_extrude:
        angle: -200
        profile: {circle: {radius: 1.5}, translate: [-6, 0, 0]}
      translate: [20, 20, 0]
    - linear_extrude:
        height: 3
        profile: {offset: {delta: 1, chamfer: true, profile: {square: {size: 4}}}}
      translate: [0, -20, 0]
    - linear_extrude:
        height: 3
        profile:
          offset: {delta: -0.5, profile: {offset: {r: 1, profile: {square: {size: 4}}}}}
      translate: [20, -20, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
