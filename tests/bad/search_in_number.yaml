params: {a: 'search(1, 2)'}
objects: []
