materials:
  "red\n": {pigment: Red}
objects: []
