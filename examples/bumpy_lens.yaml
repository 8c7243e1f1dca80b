# yaml-language-server: $schema=../schemas/scene.schema.json
# A camera with a bumpy lens (camera normal, as in the thesis' lens experiments)
# looking at the Wada spheres. Compare with the clear lens: --set bumps=0
params: {s: 2, r: s*sqrt(3/4), bumps: 0.08}
settings: {max_trace_level: 16}
camera:
  location: [0, 3, -9]
  look_at: [0, 1, 0]
  normal: {bumps: bumps, scale: 0.6, translate: [0.3, 0.1, 0]}
lights:
  - {location: [0, 2*r, -10], color: White}
  - {location: [-2*r, 2*r, 1], color: Cyan}
  - {location: [2*r, 2*r, 1], color: Magenta*0.8}
environment: {background: [0.1, 0.1, 0.15]}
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
  - plane: {normal: y, distance: -r}
    material: {pigment: {pattern: checker, color_map: [[0, White], [1, Gray30]]}, finish: {reflection: 0.2}}
