params: {a: '[i for i range(0, 3)]'}
objects: []
