"""Data package: the JSON Schema of the scene language (scene.schema.json)."""
