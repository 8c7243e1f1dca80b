define:
  disc2d: {circle: {radius: 1}}
objects:
  - linear_extrude: {height: 1, profile: {disc2d: }}
  - disc2d:
