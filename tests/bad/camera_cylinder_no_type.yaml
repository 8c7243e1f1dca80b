camera: {type: cylinder, location: [0, 0, -5]}
objects: []
