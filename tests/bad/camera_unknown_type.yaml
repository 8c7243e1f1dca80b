camera: {type: fish_eye, location: [0, 0, -5]}
objects: []
