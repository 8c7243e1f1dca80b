lights:
  - {location: [0, 9, 0], point_at: [0, 0, 0]}
objects: []
