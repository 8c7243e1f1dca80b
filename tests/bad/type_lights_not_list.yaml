lights: {location: [1, 1, 1]}
objects: []
