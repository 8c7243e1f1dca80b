params: {p: 1 < 2 < 3}
objects: []
