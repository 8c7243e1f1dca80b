params: {a: 'min([])'}
objects: []
