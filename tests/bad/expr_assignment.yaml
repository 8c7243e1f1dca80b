params: {p: 'a = 1'}
objects: []
