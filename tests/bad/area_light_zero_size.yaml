lights:
  - {location: [0, 9, 0], area_light: {axis1: x, axis2: z, size1: 0, size2: 3}}
objects: []
