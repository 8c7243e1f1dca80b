objects: []
objects: []
