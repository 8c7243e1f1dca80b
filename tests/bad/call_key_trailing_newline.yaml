define:
  ball: {sphere: {radius: 1}}
objects:
  - "ball\n":
