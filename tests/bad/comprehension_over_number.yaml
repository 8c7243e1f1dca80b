params: {a: '[i for i in 3]'}
objects: []
