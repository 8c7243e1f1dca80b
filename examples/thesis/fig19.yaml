# yaml-language-server: $schema=../../schemas/scene.schema.json
# Thesis figure 19: optical basins of Wada, four touching mirror spheres seen from
# below. Radius r = s*sqrt(3/4); three centres on a circle of radius s, one above.
params: {s: 2, r: s*sqrt(3/4)}
settings: {max_trace_level: 256}
camera:
  location: [0, -1.5, 0]
  look_at: [0, 0, -0.1]
  rotate: [0, 180, 0]
lights:
  - {location: [0, -10, 0], color: White*0.6}
  - {location: [0, -100, 0], color: Yellow*0.6}
  - {location: [0, 2*r, 10], color: Pink}
  - {location: [-2*r, 2*r, 1], color: Green}
  - {location: [2*r, 2*r, 1], color: Red}
default: {finish: F_MetalE}
objects:
  - union:
      - sphere: {center: [s*sqrt(3/4), 0, s/2], radius: r}
        material: {pigment: MediumForestGreen}
      - sphere: {center: [-s*sqrt(3/4), 0, s/2], radius: r}
        material: {pigment: Yellow}
      - sphere: {center: [0, 0, -s], radius: r}
        material: {pigment: Blue}
      - sphere: {center: [0, 2*r*sqrt(2/3), 0], radius: r}
        material: {pigment: Red}
    no_shadow: true
