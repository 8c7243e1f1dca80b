params: {a: 'rands(0, 1, -2, 7)'}
objects: []
