// Hand-written SDL of tests/test_warps.py's scene: gencompile's SDL must render like it
// (PSNR >= 40 dB at 160x120).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { <-1.3, 0, 0>, 1
  pigment { checker White, Black warp { spherical orientation y dist_exp 1 } scale 0.2 }
}
cylinder { <1.3, -1, 0>, <1.3, 1, 0>, 0.9
  pigment { checker Red, White warp { cylindrical orientation y } scale 0.25 }
}
torus { 0.7, 0.25
  pigment { checker Blue, Yellow warp { toroidal orientation y major_radius 0.7 } scale <0.5, 0.1, 1> }
  rotate -60*x translate -1.5*y
}
plane { z, 2
  pigment { hexagon Gray, White, Orange warp { planar z, 0.3 } warp { cubic } scale 0.3 }
}
