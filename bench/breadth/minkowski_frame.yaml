# bench/breadth.py: minkowski_frame.scad, in OpenSCAD's z-up frame, then the matrix
# swapping y and z (the STL swaps back).
objects:
  - minkowski:
      - difference:
          - box: {corner1: [-15, -15, -3], corner2: [15, 15, 3]}
          - box: {corner1: [-10, -10, -5], corner2: [10, 10, 5]}
      - sphere: {radius: 1.5}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
