# yaml-language-server: $schema=../schemas/scene.schema.json
# Triangles and triangle meshes, as POV-Ray has them: a fan of flat triangles made by a
# generator, a smooth_triangle shaded by its corner normals, an open mesh2 (a surface:
# viewers show it from both sides, a printer gets nothing), a closed mesh2, which is a
# solid: here an octahedron cut by a box in CSG, and POV-Ray's inline mesh of triangles
# (triangle_mesh), here a closed tetrahedron.
camera: {location: [0, 3, -6], look_at: [0, 0.7, 0], angle: 50}
lights:
  - {location: [4, 8, -6], color: White}
  - {location: [-5, 3, -4], color: White*0.4, shadowless: true}
environment: {background: [0.12, 0.12, 0.15]}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - repeat: {k: {from: 0, to: 5}}               # a fan of six flat triangles
    triangle: {corner1: [0, 0.05, 0], corner2: [cos(k*pi/3), 0.05, sin(k*pi/3)],
               corner3: [cos((k + 0.8)*pi/3), 0.05, sin((k + 0.8)*pi/3)]}
    material: {pigment: [0.9, 0.3 + 0.1*k, 0.2]}
    translate: [-2.2, 0, 0]
  - smooth_triangle: {corner1: [-1, 0, 0], normal1: [-1, 0, -1], corner2: [1, 0, 0],
                      normal2: [1, 0, -1], corner3: [0, 1.6, 0], normal3: [0, 1, -1]}
    material: {pigment: [0.3, 0.8, 0.4], finish: {specular: 0.6}}
    translate: [0, 0, 0.5]
  - mesh2:                                      # an open, folded sheet with shading normals
      vertices: [[-0.8, 0, 0], [0.8, 0, 0], [-0.8, 1, 0.5], [0.8, 1, 0.5], [-0.8, 2, 0], [0.8, 2, 0]]
      normals: [[0, -0.45, -1], [0, -0.45, -1], [0, 0, -1], [0, 0, -1], [0, 0.45, -1], [0, 0.45, -1]]
      faces: [[0, 1, 3], [0, 3, 2], [2, 3, 5], [2, 5, 4]]
    material: {pigment: [0.4, 0.6, 0.95], finish: {specular: 0.4}}
    translate: [0, 0, 2]
  - difference:                                 # a closed mesh2 is a solid
      - mesh2:
          vertices: [[1, 0, 0], [0, 0, 1], [-1, 0, 0], [0, 0, -1], [0, 1, 0], [0, -1, 0]]
          faces: [[4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3], [5, 0, 1], [5, 1, 2], [5, 2, 3], [5, 3, 0]]
      - box: {corner1: [-1.2, 0.3, -1.2], corner2: [0, 1.2, 0]}
    translate: [2.2, 1, 0]
    material: {pigment: [0.9, 0.7, 0.2], finish: {specular: 0.4}}
  - triangle_mesh:                              # POV-Ray's mesh { triangle {...} ... }
      triangles:
        - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0.5, 0, 0.87]}
        - triangle: {corner1: [0, 0, 0], corner2: [0.5, 0.8, 0.29], corner3: [1, 0, 0]}
        - triangle: {corner1: [1, 0, 0], corner2: [0.5, 0.8, 0.29], corner3: [0.5, 0, 0.87]}
        - triangle: {corner1: [0.5, 0, 0.87], corner2: [0.5, 0.8, 0.29], corner3: [0, 0, 0]}
    translate: [1.6, 0, 2]
    material: {pigment: [0.8, 0.3, 0.8], finish: {specular: 0.4}}
