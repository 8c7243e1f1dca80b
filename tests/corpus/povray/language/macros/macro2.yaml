# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/language/macros/macro2.pov (CC-BY 3.0, Persistence of Vision
# Raytracer Pty. Ltd.), translated: a macro that re-declares an object turned about an
# axis. Turn_Me is a template whose param Stuff is an object (object{Stuff rotate
# Axis*Degrees}); gencompile's names are not re-declared, so each call names its result
# anew (Thing, Thing_2, Thing_3: the Things the scene sees after each call), and a use
# of Thing after a call is a use of the newest name. The camera's right is
# x*image_width/image_height at the test's 4:3 size.
settings: {assumed_gamma: 1.0}
default: {finish: {ambient: 0.1, diffuse: 0.9}}
lights:
  - {location: [1000, 1000, -1000], color: White}
camera:
  location: [3, 3, -10]
  right: x*image_width/image_height
  angle: 35
  look_at: [0, 0, 0]
define:
  Turn_Me:                                  # #macro Turn_Me(Stuff, Degrees, Axis)
    params: [Stuff, Degrees, Axis]
    Stuff:                                  #   #declare Stuff = object{Stuff rotate Axis*Degrees}
    rotate: Axis*Degrees
  Thing:                                    # cone{0, 1/2, y, 0}
    cone: {base: [0, 0, 0], base_radius: 0.5, cap: [0, 1, 0], cap_radius: 0}
  Thing_2: {Turn_Me: {Stuff: {Thing: }, Degrees: -90, Axis: x}}     # Turn_Me(Thing, -90, x)
  Thing_3: {Turn_Me: {Stuff: {Thing_2: }, Degrees: -90, Axis: y}}   # Turn_Me(Thing, -90, y)
objects:
  - union:
      - plane: {normal: y, distance: -2}
      - plane: {normal: -z, distance: -10}
      - plane: {normal: x, distance: -10}
    material: {pigment: {pattern: checker, color_map: [[0, "[1, 1, 1]*0.9"], [1, "[1, 1, 1]*1.2"]]}}
  - Thing:                                  # the original Thing
    material: [1, 0, 0]
    translate: -2.25*x
  - Thing_2:                                # Thing after the first turn
    material: [0, 1, 1]
  - Thing_3:                                # Thing after the second
    material: [1, 1, 0]
    translate: 2.25*x
