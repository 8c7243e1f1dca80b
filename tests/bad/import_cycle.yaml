import: [import_cycle.yaml]
objects: []
