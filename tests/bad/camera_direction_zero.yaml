camera: {location: [0, 0, -5], direction: 0}
objects: []
