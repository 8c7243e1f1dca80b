lights:
  - {location: [0, 9, 0], area_light: {axis1: x, axis2: z, size1: 3, size2: 4, circular: true, orient: true}}
objects: []
