params: {a: '[i for i in range(0, 2000000)]'}
objects: []
