# bench/breadth.py: minkowski_plate.scad, in OpenSCAD's z-up frame, then the matrix
# swapping y and z (the STL swaps back).
objects:
  - minkowski:
      - box: {corner1: [-20, -15, -2], corner2: [20, 15, 2]}
      - sphere: {radius: 2}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
