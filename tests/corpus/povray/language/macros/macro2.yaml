# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/language/macros/macro2.pov (CC-BY 3.0, Persistence of Vision
# Raytracer Pty. Ltd.), translated: a macro that re-declares an object turned about an
# axis. gencompile's names are not re-declared: each turn is a template call that turns
# what it is given, and the second turn nests the first, as the macro's second call
# turned the already turned Thing. The camera's right is x*image_width/image_height at
# the test's 4:3 size.
settings: {assumed_gamma: 1.0}
default: {finish: {ambient: 0.1, diffuse: 0.9}}
lights:
  - {location: [1000, 1000, -1000], color: White}
camera:
  location: [3, 3, -10]
  right: [1.3333333333333333, 0, 0]
  angle: 35
  look_at: [0, 0, 0]
define:
  Thing:                                    # cone{0, 1/2, y, 0}
    cone: {base: [0, 0, 0], base_radius: 0.5, cap: [0, 1, 0], cap_radius: 0}
  Turn_Me:                                  # #macro Turn_Me(Stuff, Degrees, Axis)
    params: [Degrees, Axis, turns]
    if: turns > 1
    then:
      Turn_Me: {Degrees: -90, Axis: x, turns: turns - 1}
      rotate: Axis*Degrees
    else:
      Thing:
      rotate: Axis*Degrees
objects:
  - union:
      - plane: {normal: y, distance: -2}
      - plane: {normal: -z, distance: -10}
      - plane: {normal: x, distance: -10}
    material: {pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*0.9"], [1, "[1, 1, 1]*1.2"]]}}
  - Thing:                                  # the original Thing
    material: [1, 0, 0]
    translate: -2.25*x
  - Turn_Me: {Degrees: -90, Axis: x, turns: 1}   # Turn_Me(Thing, -90, x)
    material: [0, 1, 1]
  - Turn_Me: {Degrees: -90, Axis: y, turns: 2}   # and Turn_Me(Thing, -90, y) after it
    material: [1, 1, 0]
    translate: 2.25*x
