import: [not_there.yaml]
objects: []
