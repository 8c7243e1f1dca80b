params: {a: '[for (i = [0:3]) i]'}
objects: []
