params:
  "p\n": 1
objects: []
