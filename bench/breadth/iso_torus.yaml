# bench/breadth.py: an isosurface torus (R 1, r 0.25: volume 2 pi^2 R r^2) to STL.
params: {R: 1, r: 0.25}
objects:
  - isosurface:
      function: sqrt((sqrt(x*x + z*z) - R)^2 + y*y) - r
      contained_by: {box: {corner1: [-1.3, -0.3, -1.3], corner2: [1.3, 0.3, 1.3]}}
