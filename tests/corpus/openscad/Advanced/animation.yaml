# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Advanced/animation.scad (CC0), translated at $t = 0 (what an export
# gives): written in OpenSCAD's z-up frame, then the matrix swapping y and z into
# gencompile's frame (the STL swaps back). The plate is under `%` (shown, never exported),
# so the STL, and this translation, is the arm. OpenSCAD's trigonometry is in degrees.
params:
  arm1_length: 70
  arm2_length: 50
  r: 2
  t: 0
  # position(t), t < 0.5
  px: 200*t - 50
  py: 30*sin(radians(5*360*t)) + 60
  sq: px*px + py*py
  angB: 180 - degrees(acos((arm2_length^2 + arm1_length^2 - sq)/(2*arm1_length*arm2_length)))
  a2: 90 - degrees(acos((arm2_length^2 - arm1_length^2 + sq)/(2*arm2_length*sqrt(sq)))) - degrees(atan2(px, py))
  a1: a2 + angB
define:
  segment:                              # hull() { sphere(r); translate([l, 0, 0]) sphere(r); }
    params: [l]
    hull:
      - sphere: {radius: r}
      - sphere: {center: [l, 0, 0], radius: r}
  arm:
    union:
      - sphere: {radius: 2*r}
      - cylinder: {base: [0, 0, -3*r], cap: [0, 0, 3*r], radius: 2}   # h = 6r, centred
      - segment: {l: arm1_length}
        rotate: [0, 0, a1]
      - union:
          - sphere: {radius: 2*r}
          - segment: {l: arm2_length}
            rotate: [0, 0, a2]
        translate: [arm1_length*cos(radians(a1)), arm1_length*sin(radians(a1)), 0]
      - cone: {base: [0, 0, -2*r], base_radius: 0, cap: [0, 0, 2*r], cap_radius: r}
        translate: [px, py, -r/2]
objects:
  - arm:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
