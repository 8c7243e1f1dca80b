? [a, b]
: 1
objects: []
