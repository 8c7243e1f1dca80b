params: {s: 'format(1, 2000000, 0)'}
objects: []
