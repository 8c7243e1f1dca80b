# yaml-language-server: $schema=../schemas/scene.schema.json
# Meshes from data: a polyhedron given by its points and faces (all faces listed in
# one turning sense seen from outside; checked for closure), and a mesh
# imported from an STL file beside the scene (STL, OBJ, 3MF and glb are read), cut by a
# box. POV-Ray has neither object: both are written as mesh2.
camera: {location: [0, 2.5, -5], look_at: [0, 0.6, 0], angle: 50}
lights:
  - {location: [4, 8, -6], color: White}
  - {location: [-5, 3, -4], color: White*0.4, shadowless: true}
environment: {background: [0.12, 0.12, 0.15]}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - polyhedron:                         # a square pyramid
      points: [[1, 0, 0], [0, 0, 1], [-1, 0, 0], [0, 0, -1], [0, 1.4, 0]]
      faces: [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3]]
    translate: [-1.3, 0, 0]
    material: {pigment: [0.9, 0.7, 0.2]}
  - difference:
      - mesh: {file: data/icosphere.stl}
        scale: 2
      - box: {corner1: [-1.2, 0.1, -1.2], corner2: [1.2, 1.2, 0.2]}
    translate: [1.2, 1, 0]
    material: {pigment: [0.3, 0.6, 0.9], finish: {specular: 0.4}}
