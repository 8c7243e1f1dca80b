# yaml-language-server: $schema=../../schemas/scene.schema.json
# A library examples/orrery.yaml imports: its params, functions, materials and
# definitions join the scene's (an imported file has no objects of its own).
params:
  tilt: 8                     # degrees the orbits lean towards the camera
functions:
  # where a body on a circular orbit of radius r and period p stands at time t
  orbit: {params: [r, p, t], let: {a: 2*pi*t/p}, value: "r*[cos(a), 0, sin(a)]"}
materials:
  brass: {pigment: [0.78, 0.57, 0.11], finish: {specular: 0.5, roughness: 0.05}}
define:
  ring:                       # an orbit's track: a ring of beads
    params: [r]
    union:
      - repeat: {k: {from: 0, to: 'floor(6*r) - 1'}}
        sphere: {center: "orbit(r, floor(6*r), k)", radius: 0.035}
    material: brass
