# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/lights/phot_met_glass.pov (by Christoph Hormann; CC-BY 3.0, see
# the original beside this file), translated: metal, glass and photons. glass.inc's
# Col_Glass_Clear, F_Glass6, I_Glass_Exp(2) and Col_Red_03 are written by value.
settings:
  assumed_gamma: 1.0
  max_trace_level: 25
  photons: {spacing: 0.03, autostop: 0, jitter: 0}
camera: {location: [20, 5, 10], right: 2*x, look_at: [0, -1, 0], angle: 34}
lights:
  - location: [-3, 10, 18]
    color: [1.3, 1.2, 1.1]
    photons: {reflection: true, refraction: true}
materials:
  Metal_Texture:
    pigment: [0.5, 0.5, 0.6]
    finish: {ambient: 0.0, diffuse: 0.15, specular: 0.3, roughness: 0.01,
             reflection: {min: 0.8, metallic: 1}}
define:
  Box: {box: {corner1: -1, corner2: 1}}
  Metal_Obj_1:
    difference:
      - Box:
      - {Box: , scale: [0.8, 0.8, 1.5]}
      - {Box: , scale: [0.8, 1.5, 0.8]}
      - {Box: , scale: [1.5, 0.8, 0.8]}
    material: Metal_Texture
    rotate: 12*y
  Metal_Obj_2:
    difference:
      - cylinder: {base: -1.0*y, cap: 0.0*y, radius: 6.0}
      - cylinder: {base: -2.0*y, cap: 1.0*y, radius: 5.8}
    material: Metal_Texture
objects:
  - plane: {normal: y, distance: -1}
    material: {pigment: [1, 1, 1]}
  - sphere: {radius: 1}                 # the sky
    material:
      pigment: {pattern: gradient_y, color_map: [[0.0, [1, 1, 1]], [0.3, [0.6, 0.65, 1.0]]]}
      finish: {ambient: 1, diffuse: 0}
    scale: 1000
    hollow: true
  - union:
      - Metal_Obj_1:
      - Metal_Obj_2:
      - sphere: {radius: 1}
        material:
          pigment: [1.0, 1.0, 1.0, 1.0]          # Col_Glass_Clear
          finish: {specular: 0.6, roughness: 0.002, ambient: 0, diffuse: 0.1, brilliance: 5,
                   reflection: {min: 0.1, max: 1.0, fresnel: true}, conserve_energy: true}   # F_Glass6
          interior: {ior: 1.5, fade_distance: 2, fade_power: 1001,                        # I_Glass_Exp(2)
                     fade_color: [0.75, 0.20, 0.25]}                                      # Col_Red_03
    photons: {target: true, reflection: true, refraction: true, collect: false}
