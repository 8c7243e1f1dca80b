settings: {max_trace_level: 1000}
objects: []
