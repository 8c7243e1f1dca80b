objects: [1, 2
