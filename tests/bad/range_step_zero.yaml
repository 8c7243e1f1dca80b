params: {a: 'range(0, 3, 0)'}
objects: []
