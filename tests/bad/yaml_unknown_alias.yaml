objects: *nothing
