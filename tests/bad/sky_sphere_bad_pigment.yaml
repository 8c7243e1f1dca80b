environment:
  sky_sphere: {pigment: {pattern: bozo}}
objects: []
