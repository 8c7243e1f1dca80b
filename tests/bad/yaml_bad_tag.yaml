objects: !!python/object:os.system []
