lights:
  - {location: [0, 9, 0], fade_distance: 0, fade_power: 2}
objects: []
