camera: {location: [0, 0, -5], look_at_: [0, 0, 0]}
objects: []
