define:
  "b\n#fopen F \"p.txt\" write": {sphere: {radius: 1}}
objects: []
