import: [../../../etc/passwd]
objects: []
