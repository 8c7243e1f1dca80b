objcts: []
