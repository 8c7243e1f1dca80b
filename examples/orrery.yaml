# yaml-language-server: $schema=../schemas/scene.schema.json
# An orrery: the planets are a table (a list of mappings), placed by a user function of
# POV-Ray's `clock` (render --frames 24 --animation orrery.gif moves them), the rings
# and a moon come from an imported library, and the sun's rays are a list of vectors.
import: [library/orrery_parts.yaml]
params:
  planets:
    - {r: 1.0, p: 0.24, at: 0.15, size: 0.10, color: [0.7, 0.7, 0.7]}
    - {r: 1.6, p: 0.62, at: 0.30, size: 0.16, color: [0.9, 0.7, 0.3]}
    - {r: 2.3, p: 1.00, at: 0.62, size: 0.18, color: [0.2, 0.45, 1.0]}
    - {r: 3.1, p: 1.88, at: 1.20, size: 0.14, color: [0.9, 0.3, 0.15]}
  rays: [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]]
camera: {location: [0, 4.2, -6.5], look_at: [0, -0.3, 0], angle: 52}
lights:
  - {location: [0, 0, 0], color: White}
  - {location: [-4, 9, -8], color: White*0.5, shadowless: true}
environment: {background: [0.01, 0.01, 0.03]}
objects:
  - union:
      - sphere: {radius: 0.45}
        material: {pigment: [1, 0.85, 0.3], finish: {ambient: 1, diffuse: 0}}
        no_shadow: true
      - repeat: {d: rays}
        cone: {base: 0.4*d, base_radius: 0.06, cap: 0.7*d, cap_radius: 0}
        material: {pigment: [1, 0.7, 0.2], finish: {ambient: 1, diffuse: 0}}
        no_shadow: true
      - repeat: {q: planets}
        sphere: {center: "orbit(q.r, q.p, clock + q.at)", radius: q.size}
        material: {pigment: q.color, finish: {specular: 0.4, roughness: 0.03}}
      - repeat: {q: "planets[2:4]"}  # the outer two have a moon
        let: {here: "orbit(q.r, q.p, clock + q.at)"}
        sphere: {center: "here + orbit(q.size + 0.12, q.p/6, clock)", radius: 0.05}
        material: [0.8, 0.8, 0.8]
      - repeat: {q: planets}
        ring: {r: q.r}
    rotate: [tilt, 0, 0]
