define:
  "ball\n": {sphere: {radius: 1}}
objects:
  - ball:
