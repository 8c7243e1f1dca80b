params: {a: '[j for i in range(0, 3) let j i]'}
objects: []
