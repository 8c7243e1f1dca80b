// Hand-written SDL of examples/finishes.yaml, for tests/test_looks.py: the render of
// gencompile's SDL must match this one (PSNR >= 40 dB at 160x120).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 10 }
background { rgb <0.10, 0.12, 0.16> }
camera { location <0, 3.2, -8> look_at <0, 0.9, 0> angle 48 }
light_source {
  <-4, 8, -6> White
  area_light <1.5, 0, 0>, <0, 0, 1.5>, 4, 4 adaptive 1
}
light_source { <6, 5, -8> White*0.3 shadowless }

#declare Plastic = texture { pigment { rgb <0.85, 0.15, 0.1> } finish { phong 0.9 phong_size 60 } }

plane { y, 0
  pigment { checker rgb 0.75, rgb <0.35, 0.35, 0.4> scale 0.8 }
  finish { diffuse 0.8 reflection { 0, 0.3 fresnel on } conserve_energy }
}
sphere { <-3, 0.6, 1.2>, 0.6 texture { Plastic } }
sphere { <-1.5, 0.6, 1.2>, 0.6
  pigment { rgb <0.2, 0.5, 0.9> }
  finish { specular 0.7 roughness 0.02 ambient rgb <0.02, 0.02, 0.08> }
}
sphere { <0, 0.6, 1.2>, 0.6
  pigment { rgb <0.9, 0.7, 0.3> }
  finish {
    diffuse 0.3 specular 0.8 roughness 0.005 metallic 0.8 brilliance 3
    reflection { rgb <0.3, 0.25, 0.1>, rgb <0.7, 0.6, 0.3> falloff 2 metallic 1 }
  }
}
sphere { <1.5, 0.6, 1.2>, 0.6
  pigment { rgb 0.3 }
  finish { irid { 0.35 thickness 0.5 turbulence 0.3 } crand 0.05 phong 0.5 }
}
sphere { <3, 0.6, 1.2>, 0.6
  pigment { rgb <1, 0.85, 0.4> }
  finish { emission rgb <0.5, 0.35, 0.1> diffuse 0.4 }
}
sphere { <-2.2, 0.8, -1.2>, 0.8
  pigment { rgbf <0.9, 1, 0.95, 0.9> }
  finish { specular 0.9 roughness 0.001 reflection { 0.02, 1 fresnel on } conserve_energy }
  interior {
    ior 1.5 dispersion 1.02 dispersion_samples 7
    fade_distance 1.5 fade_power 2 fade_color rgb <0.2, 0.8, 0.5>
  }
}
sphere { <2.0, 0.8, -1.2>, 0.8
  pigment { White transmit 1 }
  interior {
    media {
      emission rgb <2.5, 1.0, 0.2>
      absorption rgb <0.1, 0.3, 0.6>
      method 3 intervals 1 samples 5, 5
      density { onion color_map { [0 White] [0.6 rgb 0.3] [1 Black] } scale 0.8 }
    }
  }
  hollow
}
