# Every key of the looks at once (tests/test_looks.py: POV-Ray must parse and render its SDL).
settings:
  assumed_gamma: 1
  charset: utf8
  max_intersections: 128
  number_of_waves: 5
  noise_generator: 2
  irid_wavelength: [0.25, 0.18, 0.14]
  photons: {spacing: 0.5, gather: [20, 100], autostop: 0, jitter: 0.4, media: 10, max_trace_level: 5, adc_bailout: 0.01, expand_thresholds: [0.2, 40], radius: 0.3}
  radiosity: {count: 3, nearest_count: 1, pretrace_start: 0.5, pretrace_end: 0.5, recursion_limit: 1, normal: true, media: false, always_sample: false}
camera: {type: cylinder, cylinder_type: 2, location: [0, 2, -6], look_at: 0, angle: 90,
         focal_blur: {aperture: 0.2, focal_point: 0, blur_samples: [4, 8], confidence: 0.9, variance: 0.01}}
environment:
  background: {color: White, transmit: 0.5}
  sky_sphere: {pigment: [{pattern: gradient_y, color_map: [[0, White], [1, Blue]]}], emission: 0.8, rotate: [0, 20, 0]}
  fog: [{distance: 9, color: White, turbulence: 0.3, octaves: 3, omega: 0.4, lambda: 2, turb_depth: 0.4, up: y, type: ground, alt: 1, offset: 0, rotate: [0, 10, 0]}]
  rainbow: {direction: z, angle: 42, width: 5, distance: 100, jitter: 0.01, up: y, arc_angle: 120, falloff_angle: 30, color_map: [[0, Red], [1, Blue]]}
  media: {scattering: {type: 4, color: 0.01, extinction: 0.5}, samples: [2, 4], method: 3, intervals: 1, confidence: 0.9, variance: 0.01, ratio: 0.9, jitter: 0.1, aa_level: 2, aa_threshold: 0.1}
lights:
  - location: [3, 5, -3]
    area_light: {axis1: x, axis2: z, size1: 2, size2: 2, adaptive: 1, jitter: true, circular: true, orient: true}
    fade_distance: 3
    fade_power: 2
    media_interaction: true
    media_attenuation: true
    photons: {reflection: true, refraction: true, area_light: true}
    looks_like: {sphere: {radius: 0.1}}
  - {location: [0, 5, 0], spotlight: {point_at: 0, cylinder: true, radius: 1, falloff: 2, tightness: 3}, projected_through: {box: {corner1: -0.5, corner2: 0.5}}}
  - {location: [5, 5, 0], parallel: true, point_at: [0, 0, 0]}
objects:
  - sphere: {radius: 1}
    hollow: true
    photons: {target: 0.5, refraction: true, reflection: true, collect: false, pass_through: false}
    material:
      pigment: [1, 1, 1, 0.5, 0.3]
      finish: {ambient: [0.1, 0.1, 0.1], diffuse: 0.6, specular: 0.3, roughness: 0.02, brilliance: 2, phong: 0.5, phong_size: 30, metallic: 0.5, crand: 0.1, emission: 0.1, irid: {amount: 0.2, thickness: 0.3, turbulence: 0.1}, conserve_energy: true, reflection: {min: 0.1, max: 0.8, fresnel: true, falloff: 2, exponent: 0.9, metallic: 0.3}}
      interior:
        ior: 1.3
        caustics: 0.5
        dispersion: 1.01
        dispersion_samples: 5
        fade_distance: 2
        fade_power: 1001
        fade_color: [0.5, 0.2, 0.2]
        media:
          - {emission: 0.3, absorption: [0.1, 0.2, 0.3], density: [{pattern: bozo, color_map: [[0, White], [1, Black]], scale: 0.3}, 0.5], method: 2, intervals: 3, samples: 2, translate: [0, 0.1, 0]}
          - {scattering: {type: 5, color: [0.1, 0.1, 0.1], eccentricity: 0.5}}
  - plane: {normal: y, distance: -1}
    photons: {collect: true}
