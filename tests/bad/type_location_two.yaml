camera: {location: [0, 0], look_at: [0, 0, 0]}
objects: []
