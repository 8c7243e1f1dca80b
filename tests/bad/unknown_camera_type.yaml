camera: {type: fisheeye, location: [0, 0, -5]}
objects: []
