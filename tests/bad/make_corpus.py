#!/usr/bin/env python3
"""Writes the bad-scene corpus: one file per case, and expected.json with the diagnostic
each must produce ("line:col: message"). Run it after adding a case, then review the
diff of expected.json: `python tests/bad/make_corpus.py --record` fills in what the
compiler says now."""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
H = "camera: {location: [0, 0, -5], look_at: [0, 0, 0]}\nlights:\n  - {location: [9, 9, -9]}\n"


def obj(body):
    return H + "objects:\n" + body


CASES = {
    # --- YAML syntax
    "yaml_unclosed_flow": "objects:\n  - sphere: {radius: 1\n",
    "yaml_unclosed_list": "objects: [1, 2\n",
    "yaml_bad_indent": "objects:\n  - sphere:\n      radius: 1\n     center: [0, 0, 0]\n",
    "yaml_tab_indent": "objects:\n\t- sphere: {radius: 1}\n",
    "yaml_unclosed_quote": "objects:\n  - sphere: {radius: 'sin(1}\n",
    "yaml_duplicate_key": "objects: []\nobjects: []\n",
    "yaml_unknown_alias": "objects: *nothing\n",
    "yaml_two_documents": "objects: []\n---\nobjects: []\n",
    "yaml_bad_tag": "objects: !!python/object:os.system []\n",
    "yaml_complex_key": "? [a, b]\n: 1\nobjects: []\n",
    # --- the file itself
    "file_empty": "",
    "file_only_comments": "# nothing here\n# at all\n",
    "file_top_list": "- sphere: {radius: 1}\n",
    "file_top_scalar": "just a string\n",
    "file_top_number": "42\n",
    "file_non_utf8": b"objects:\n  - sphere: {radius: 1}  # caf\xe9\n",
    "file_binary_junk": bytes(range(256)) * 4,
    "file_nul_byte": b"objects: []\n\x00\n",
    "file_alias_bomb": "\n".join(["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"] +
                                 [f"a{i}: &a{i} [" + ", ".join([f"*a{i-1}"] * 10) + "]"
                                  for i in range(1, 9)] + ["objects: *a8"]) + "\n",
    "file_deep_nesting": "objects: " + "[" * 10000 + "]" * 10000 + "\n",
    "file_deep_mappings": "objects:\n  - " + "union: [" * 300 + "]" * 300 + "\n",
    # --- wrong types and missing keys, at every level
    "type_objects_not_list": "objects: {sphere: {radius: 1}}\n",
    "type_object_not_mapping": "objects:\n  - 5\n",
    "type_camera_not_mapping": "camera: [0, 0, 0]\nobjects: []\n",
    "type_location_two": "camera: {location: [0, 0], look_at: [0, 0, 0]}\nobjects: []\n",
    "type_lights_not_list": "lights: {location: [1, 1, 1]}\nobjects: []\n",
    "missing_light_location": "lights:\n  - {color: White}\nobjects: []\n",
    "missing_objects": "camera: {location: [0, 0, -5], look_at: [0, 0, 0]}\n",
    "missing_sphere_radius": obj("  - sphere: {center: [0, 0, 0]}\n"),
    "missing_box_corner": obj("  - box: {corner1: [0, 0, 0]}\n"),
    "missing_cone_radius": obj("  - cone: {base: 0, base_radius: 1, cap: [0, 1, 0]}\n"),
    "type_radius_vector": obj("  - sphere: {radius: [1, 2, 3]}\n"),
    "type_radius_bool": obj("  - sphere: {radius: true}\n"),
    "type_hollow_string": obj("  - sphere: {radius: 1}\n    hollow: 'yes'\n"),
    "type_union_not_list": obj("  - union: {sphere: {radius: 1}}\n"),
    "type_union_empty": obj("  - union: []\n"),
    "type_matrix_eleven": obj("  - sphere: {radius: 1}\n    matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0]\n"),
    "type_transform_two_keys": obj("  - sphere: {radius: 1}\n    transform:\n      - {scale: 2, translate: 1}\n"),
    "type_material_number": obj("  - sphere: {radius: 1}\n    material: 5\n"),
    "type_color_map_entry": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo, color_map: [[0, Red, 3]]}}\n"),
    "type_repeat_missing_to": obj("  - repeat: {t: {from: 0}}\n    sphere: {radius: 1}\n"),
    "type_params_list": "params: {p: [1, 2]}\nobjects:\n  - sphere: {radius: p}\n",
    "type_max_trace_level": "settings: {max_trace_level: 1000}\nobjects: []\n",
    "type_fog_no_distance": "environment: {fog: {color: White}}\nobjects: []\n",
    "type_define_not_mapping": "define:\n  thing: 5\nobjects:\n  - thing:\n",
    "type_params_not_names": "define:\n  t: {params: [1], sphere: {radius: 1}}\nobjects:\n  - t: {}\n",
    "type_param_range_unknown_key": "params: {p: {value: 1, maximum: 2}}\nobjects: []\n",
    "param_range_min_above_max": "params: {p: {value: 1, min: 2, max: 1}}\nobjects: []\n",
    # --- unknown keys and names ("did you mean")
    "unknown_top_key": "objcts: []\n",
    "unknown_camera_key": "camera: {location: [0, 0, -5], look_at_: [0, 0, 0]}\nobjects: []\n",
    "unknown_sphere_field": obj("  - sphere: {radius: 1, centre: [0, 0, 0]}\n"),
    "unknown_modifier": obj("  - sphere: {radius: 1}\n    tranlsate: [1, 0, 0]\n"),
    "unknown_kind": obj("  - spher: {radius: 1}\n"),
    "unknown_material": obj("  - sphere: {radius: 1}\n    material: Chrome_Metl\n"),
    "unknown_finish": obj("  - sphere: {radius: 1}\n    material: {finish: F_MetalF}\n"),
    "unknown_colour": obj("  - sphere: {radius: 1}\n    material: {pigment: Rde}\n"),
    "unknown_pattern": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozzo, color_map: [[0, Red]]}}\n"),
    "unknown_param_of_call": "define:\n  dot: {params: [r], sphere: {radius: r}}\nobjects:\n  - dot: {rr: 1}\n",
    "unknown_radiosity_preset": "settings: {radiosity: Radiosity_Nromal}\nobjects: []\n",
    "unknown_camera_type": "camera: {type: fisheeye, location: [0, 0, -5]}\nobjects: []\n",
    "two_kinds": obj("  - sphere: {radius: 1}\n    box: {corner1: 0, corner2: 1}\n"),
    "no_kind": obj("  - translate: [1, 0, 0]\n"),
    # --- bad expressions
    "expr_syntax": obj("  - sphere: {radius: '1 +* 2'}\n"),
    "expr_unclosed": obj("  - sphere: {radius: 'sin(1'}\n"),
    "expr_unknown_name": obj("  - sphere: {radius: radius*2}\n"),
    "expr_unknown_function": obj("  - sphere: {radius: 'sinn(1)'}\n"),
    "expr_arity": obj("  - sphere: {radius: 'sin(1, 2)'}\n"),
    "expr_vector_for_number": obj("  - sphere: {radius: 'x + y'}\n"),
    "expr_number_plus_vector": obj("  - sphere: {radius: 1, center: '1 + x'}\n"),
    "expr_vector_component": obj("  - sphere: {radius: 1, center: '[x, 0, 0]'}\n"),
    "expr_chained_compare": "params: {p: 1 < 2 < 3}\nobjects: []\n",
    "expr_assignment": "params: {p: 'a = 1'}\nobjects: []\n",
    "expr_empty_parens": obj("  - sphere: {radius: '()'}\n"),
    "expr_four_vector": obj("  - sphere: {radius: 1, center: '[1, 2, 3, 4]'}\n"),
    # --- injection
    "inject_import": obj("  - sphere: {radius: '__import__(\"os\").system(\"true\")'}\n"),
    "inject_attribute": obj("  - sphere: {radius: 'pi.real'}\n"),
    "inject_dunder": obj("  - sphere: {radius: '__class__'}\n"),
    "inject_lambda": obj("  - sphere: {radius: 'lambda: 1'}\n"),
    "inject_comprehension": obj("  - sphere: {radius: '[i for i in x]'}\n"),
    "inject_fstring": obj("  - sphere: {radius: 'f\"{pi}\"'}\n"),
    "inject_string": obj("  - sphere: {radius: \"'1'\"}\n"),
    "inject_eval_call": obj("  - sphere: {radius: 'eval(1)'}\n"),
    "inject_subscript": obj("  - sphere: {radius: 'x[3]'}\n"),
    "inject_long": obj("  - sphere: {radius: '" + "1+" * 3000 + "1'}\n"),
    "inject_long_chain": obj("  - sphere: {radius: '" + "+".join(["1"] * 1999) + "'}\n"),
    "inject_nested": obj("  - sphere: {radius: '" + "(" * 200 + "1" + ")" * 200 + "'}\n"),
    "inject_semicolon": obj("  - sphere: {radius: '1; 2'}\n"),
    # --- arithmetic without a finite value
    "math_div_zero": obj("  - sphere: {radius: 1/0}\n"),
    "math_sqrt_negative": obj("  - sphere: {radius: 'sqrt(-1)'}\n"),
    "math_log_zero": obj("  - sphere: {radius: 'log(0)'}\n"),
    "math_exp_overflow": obj("  - sphere: {radius: 'exp(1000)'}\n"),
    "math_asin_domain": obj("  - sphere: {radius: 'asin(2)'}\n"),
    "math_power_zero": obj("  - sphere: {radius: '0^-1'}\n"),
    "math_in_generator": obj("  - repeat: {t: {from: -1, to: 1}}\n    sphere: {radius: '1/t'}\n"),
    "math_negative_radius": obj("  - sphere: {radius: -1}\n"),
    "math_zero_scale": obj("  - sphere: {radius: 1}\n    scale: 0\n"),
    "math_zero_step": obj("  - repeat: {t: {from: 0, to: 1, step: 0}}\n    sphere: {radius: 1}\n"),
    "math_literal_nan": obj("  - sphere: {radius: .nan}\n"),
    "math_literal_inf": obj("  - sphere: {center: [0, -.inf, 0], radius: 1}\n"),
    "math_literal_overflow": obj("  - sphere: {radius: 1e999}\n"),
    "math_huge_integer": obj("  - sphere: {radius: " + "1" * 400 + "}\n"),
    "math_huge_integer_digits": obj("  - sphere: {radius: " + "1" * 5000 + "}\n"),
    "math_product_overflow": obj("  - sphere: {radius: '1e308*10'}\n"),
    "math_vector_overflow": obj("  - sphere: {radius: 1, center: '[1, 2, 3]*1e308'}\n"),
    "math_function_overflow": obj("  - sphere: {radius: 'vlength([1e200, 1e200, 0]*1e108)'}\n"),
    "math_param_overflow": "params: {big: 1e308}\n" + obj("  - sphere: {radius: 'big + big'}\n"),
    "math_range_overflow": obj("  - repeat: {t: {from: -1e308, to: 1e308, count: 3}}\n    sphere: {radius: 1}\n"),
    "math_singular_matrix": obj("  - intersection:\n      - sphere: {radius: 1}\n"
                                "      - plane: {normal: y, distance: 0}\n"
                                "        matrix: [1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]\n"),
    # --- runaway recursion and generators
    "recursion_csg_nesting": "define:\n  t:\n    params: [n]\n    if: n > 0\n    then: "
                             "{intersection: [{difference: [{intersection: [{difference: [{union: "
                             "[{intersection: [{t: {n: n - 1}}]}]}, {sphere: {radius: 1}}]}]}, "
                             "{box: {corner1: -2, corner2: 2}}]}]}\n    else: {sphere: {radius: 1}}\n"
                             "objects:\n  - t: {n: 63}\n",
    "recursion_csg_definitions": "define:\n  d0: {sphere: {radius: 1}}\n" + "".join(
        f"  d{k}: {{intersection: [{{d{k - 1}: }}, {{sphere: {{radius: 1.5}}}}]}}\n"
        for k in range(1, 101)) + "objects:\n  - union: [{d100: }]\n",
    "definitions_bomb": "define:\n  l0: {sphere: {radius: 0.1}}\n" + "".join(
        f"  l{k}:\n    union:\n" + "".join(f"      - l{k - 1}:\n        translate: [{j}, 0, 0]\n"
                                           for j in range(10)) for k in range(1, 10))
                        + "objects:\n  - l9:\n",
    "recursion_no_base": "define:\n  t: {params: [n], t: {n: n + 1}}\nobjects:\n  - t: {n: 0}\n",
    "recursion_exponential": "define:\n  t:\n    params: [n]\n    if: n < 20\n    then:\n      union:\n"
                             + "".join("        - t: {n: n + 1}\n" for _ in range(5))
                             + "    else: {sphere: {radius: 1}}\nobjects:\n  - t: {n: 0}\n",
    "recursion_self_definition": "define:\n  t: {union: [{t: }]}\nobjects:\n  - t:\n",
    "generator_huge": obj("  - repeat: {t: {from: 0, to: 1e12}}\n    sphere: {radius: 1}\n"),
    "generator_huge_product": obj("  - repeat: {i: {from: 0, to: 1e6}, j: {from: 0, to: 1e6}}\n    sphere: {radius: 1}\n"),
    "generator_slow_fallback": obj("  - repeat: {t: {from: 1, to: 1000000}}\n    sphere: {radius: 0.3}\n"
                                   "    material: {pigment: {pattern: bozo, turbulence: t, "
                                   "color_map: [[0, Red], [1, Blue]]}}\n"),
    "generator_huge_count": obj("  - repeat: {t: {from: 0, to: 1, count: 1e12}}\n    sphere: {radius: 1}\n"),
    # --- transforms that compose to nothing or to infinity
    "transform_chain_underflow": "define:\n  t:\n    params: [n]\n    if: n > 0\n    then:\n"
                                 "      t: {n: n - 1}\n      scale: 1e-30\n    else:\n"
                                 "      sphere: {radius: 1}\nobjects:\n  - t: {n: 12}\n",
    "transform_chain_underflow_csg": "define:\n  t:\n    params: [n]\n    if: n > 0\n    then:\n"
                                     "      union:\n        - t: {n: n - 1}\n"
                                     "        - sphere: {radius: 1}\n      scale: [1, 1e-40, 1]\n"
                                     "    else:\n      sphere: {radius: 1}\nobjects:\n  - t: {n: 9}\n",
    "transform_chain_overflow": "define:\n  t:\n    params: [n]\n    if: n > 0\n    then:\n"
                                "      t: {n: n - 1}\n      scale: 1e40\n    else:\n"
                                "      sphere: {radius: 1}\nobjects:\n  - t: {n: 9}\n",
    "transform_chain_translate_overflow": obj("  - sphere: {radius: 1}\n    transform:\n"
                                              + "      - translate: [1e308, 0, 0]\n" * 2),
    "transform_definitions_underflow": "define:\n  d0: {sphere: {radius: 1}}\n" + "".join(
        f"  d{k}:\n    d{k - 1}:\n    scale: 1e-40\n" for k in range(1, 9))
        + "objects:\n  - d8:\n",
    "transform_matrix_chain_underflow": obj("  - sphere: {radius: 1}\n    transform:\n"
                                            + "      - matrix: [1e-90, 0, 0, 0, 1e-90, 0, 0, 0, "
                                              "1e-90, 0, 0, 0]\n" * 4),
    "transform_instances_underflow": obj("  - union:\n      - repeat: {i: {from: 1, to: 3}}\n"
                                         "        sphere: {radius: 1}\n"
                                         "        scale: '10^(-100*i)'\n    scale: 1e-100\n"),
    "transform_coordinates_overflow": obj("  - sphere: {center: [1e300, 0, 0], radius: 1}\n"
                                          "    scale: 1e10\n"),
    # --- semantic errors
    "camera_same_points": "camera: {location: [1, 1, 1], look_at: [1, 1, 1]}\nobjects: []\n",
    "set_unknown_param_in_file": "params: {a: b}\nobjects: []\n",
    "cylinder_same_ends": obj("  - cylinder: {base: [0, 0, 0], cap: [0, 0, 0], radius: 1}\n"),
    "plane_zero_normal": obj("  - plane: {normal: [0, 0, 0]}\n"),
    "checker_three_colours": obj("  - plane: {normal: y}\n    material: {pigment: {pattern: checker, color_map: [[0, Red], [0.5, Blue], [1, Green]]}}\n"),
    # --- patterns (compiler/patterns.py)
    "pattern_arg_of_another": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo, mortar: 0.1, color_map: [[0, Red], [1, Blue]]}}\n"),
    "pattern_arg_without_pattern": obj("  - sphere: {radius: 1}\n    material: {pigment: {color: Red, octaves: 3}}\n"),
    "gradient_without_direction": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: gradient, color_map: [[0, Red], [1, Blue]]}}\n"),
    "gradient_zero_direction": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: gradient, direction: 0, color_map: [[0, Red], [1, Blue]]}}\n"),
    "brick_three_colours": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: brick, color_map: [[0, Red], [0.5, Blue], [1, Green]]}}\n"),
    "mandel_zero_iterations": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: mandel, iterations: 0, color_map: [[0, Red], [1, Blue]]}}\n"),
    "facets_in_a_pigment": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: facets, color_map: [[0, Red], [1, Blue]]}}\n"),
    "normal_two_patterns": obj("  - sphere: {radius: 1}\n    material: {normal: {bumps: 0.5, dents: 0.2}}\n"),
    "normal_average_without_map": obj("  - sphere: {radius: 1}\n    material: {normal: {pattern: average}}\n"),
    "average_negative_weight": obj("  - sphere: {radius: 1}\n    material: {normal: {pattern: average, normal_map: [[-1, {bumps: 1}], [1, {dents: 1}]]}}\n"),
    "average_of_colours": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: average, color_map: [[1, Red], [1, Blue]]}}\n"),
    "image_map_not_png": obj("  - sphere: {radius: 1}\n    material: {pigment: {image_map: {file: image_map_not_png.yaml}}}\n"),
    "image_map_with_pattern": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo, image_map: {file: x.png}}}\n"),
    "pigment_map_falling": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo, pigment_map: [[0.5, Red], [0.2, Blue]]}}\n"),
    "texture_map_with_pigment": obj("  - sphere: {radius: 1}\n    material: {pattern: checker, pigment: Red, texture_map: [[0, Red], [1, Blue]]}\n"),
    "texture_pattern_without_map": obj("  - sphere: {radius: 1}\n    material: {pattern: checker, turbulence: 0.2}\n"),
    "layers_with_finish": obj("  - sphere: {radius: 1}\n    material: {layers: [Red, Blue], finish: {phong: 1}}\n"),
    "poly_exponent_without_poly_wave": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo, poly_exponent: 2, color_map: [[0, Red], [1, Blue]]}}\n"),
    "pattern_without_map": obj("  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo}}\n"),
    # --- strings that would reach an output's syntax (SDL, OBJ, XML, HTML, a terminal)
    "name_newline_obj_lines": obj('  - sphere: {radius: 1}\n    name: "cube\\nmtllib ../evil.mtl\\nv 1e9 1e9 1e9"\n'),
    "name_control_char": obj('  - sphere: {radius: 1}\n    name: "a\\x01b"\n'),
    "name_escape_sequence": obj('  - sphere: {radius: 1}\n    name: "\\e[2J\\e]0;pwned\\a"\n'),
    "name_line_separator": obj('  - sphere: {radius: 1}\n    name: "a\\Lb"\n'),
    "name_too_long": obj("  - sphere: {radius: 1}\n    name: " + "n" * 201 + "\n"),
    "define_key_trailing_newline": 'define:\n  "ball\\n": {sphere: {radius: 1}}\nobjects:\n  - ball:\n',
    "define_key_sdl_directive": 'define:\n  "b\\n#fopen F \\"p.txt\\" write": {sphere: {radius: 1}}\nobjects: []\n',
    "material_key_trailing_newline": 'materials:\n  "red\\n": {pigment: Red}\nobjects: []\n',
    "param_key_trailing_newline": 'params:\n  "p\\n": 1\nobjects: []\n',
    "repeat_var_trailing_newline": obj('  - repeat: {"t\\n": {from: 0, to: 1}}\n    sphere: {radius: 1}\n'),
    "call_key_trailing_newline": 'define:\n  ball: {sphere: {radius: 1}}\nobjects:\n  - "ball\\n":\n',
    "define_key_too_long": "define:\n  " + "d" * 252 + ": {sphere: {radius: 1}}\nobjects: []\n",
    "nul_byte_mid_line": obj("  - sphere: {radius: 1}\n    name: ab") + "\x00\n",
    "non_utf8_after_accents": b"objects: []  # caf" + "\u00e9 cr\u00e8me".encode() + b" \xff\n",
    "control_char_line_six": obj("  - sphere: {radius: 1}\n    name: a\x07b\n"),
    "escape_byte_in_source": obj("  - sphere: {radius: 1, centre: 0}  # \x1b[2J\n"),
    # --- looks: finishes, interiors, media, lights, cameras, environment
    "finish_phong_size_zero": obj("  - sphere: {radius: 1}\n    material: {finish: {phong: 1, phong_size: 0}}\n"),
    "finish_reflection_block_empty": obj("  - sphere: {radius: 1}\n    material: {finish: {reflection: {fresnel: true}}}\n"),
    "finish_unknown_key": obj("  - sphere: {radius: 1}\n    material: {finish: {phong_sise: 20}}\n"),
    "interior_ior_negative": obj("  - sphere: {radius: 1}\n    material: {interior: {ior: -1.5}}\n"),
    "media_nothing": obj("  - sphere: {radius: 1}\n    hollow: true\n    material: {interior: {media: {intervals: 2}}}\n"),
    "media_eccentricity_type": obj("  - sphere: {radius: 1}\n    hollow: true\n    material: {interior: {media: {scattering: {type: 2, color: 0.5, eccentricity: 0.3}}}}\n"),
    "media_samples_order": obj("  - sphere: {radius: 1}\n    hollow: true\n    material: {interior: {media: {emission: 1, samples: [5, 2]}}}\n"),
    "area_light_zero_size": "lights:\n  - {location: [0, 9, 0], area_light: {axis1: x, axis2: z, size1: 0, size2: 3}}\nobjects: []\n",
    "area_light_orient_square": "lights:\n  - {location: [0, 9, 0], area_light: {axis1: x, axis2: z, size1: 3, size2: 4, circular: true, orient: true}}\nobjects: []\n",
    "light_point_at_not_parallel": "lights:\n  - {location: [0, 9, 0], point_at: [0, 0, 0]}\nobjects: []\n",
    "light_fade_distance_zero": "lights:\n  - {location: [0, 9, 0], fade_distance: 0, fade_power: 2}\nobjects: []\n",
    "camera_cylinder_no_type": "camera: {type: cylinder, location: [0, 0, -5]}\nobjects: []\n",
    "camera_cylinder_type_other": "camera: {type: fisheye, cylinder_type: 2, location: [0, 0, -5]}\nobjects: []\n",
    "camera_unknown_type": "camera: {type: fish_eye, location: [0, 0, -5]}\nobjects: []\n",
    "camera_aperture_zero": "camera: {location: [0, 0, -5], focal_blur: {aperture: 0, focal_point: 0}}\nobjects: []\n",
    "camera_direction_zero": "camera: {location: [0, 0, -5], direction: 0}\nobjects: []\n",
    "camera_image_size_function": "camera: {location: [0, 0, -5], right: x*rand(image_width)}\nobjects: []\n",
    "image_width_outside_camera": obj("  - sphere: {radius: image_width/640}\n"),
    "fog_octaves_without_turbulence": "environment:\n  fog: {distance: 5, color: White, octaves: 3}\nobjects: []\n",
    "fog_octaves_too_many": "environment:\n  fog: {distance: 5, color: White, turbulence: 0.5, octaves: 11}\nobjects: []\n",
    "sky_sphere_bad_pigment": "environment:\n  sky_sphere: {pigment: {pattern: bozo}}\nobjects: []\n",
    "photons_spacing_and_count": "settings:\n  photons: {spacing: 0.1, count: 1000}\nobjects: []\n",
    "rainbow_zero_width": "environment:\n  rainbow: {direction: z, angle: 42, width: 0, distance: 100, color_map: [[0, Red], [1, Blue]]}\nobjects: []\n",
    # user functions, let, lists, imports (issue 12)
    "fn_unknown": "functions:\n  fac: {params: [n], value: n}\nobjects:\n"
                  "  - sphere: {radius: 'fact(3)'}\n",
    "fn_arity": "functions:\n  f: {params: [n], value: n}\nobjects:\n"
                "  - sphere: {radius: '1 + f(1, 2)'}\n",
    "fn_runaway": "functions:\n  f: {params: [n], value: 'f(n + 1)'}\nobjects:\n"
                  "  - sphere: {radius: 'f(1)'}\n",
    "fn_body_error": "functions:\n  f: {params: [n], value: 'n / (n - 1)'}\nobjects:\n"
                     "  - sphere: {radius: 'f(1)'}\n",
    "fn_builtin_name": "functions:\n  sin: {params: [n], value: n}\nobjects: []\n",
    "fn_missing_value": "functions:\n  f: {params: [n]}\nobjects: []\n",
    "list_index_range": "params: {r: [1, 2]}\nobjects:\n  - sphere: {radius: 'r[2]'}\n",
    "list_index_fraction": "params: {r: [1, 2]}\nobjects:\n  - sphere: {radius: 'r[0.5]'}\n",
    "list_field_unknown": "params: {parts: [{r: 1}]}\nobjects:\n  - repeat: {q: parts}\n"
                          "    sphere: {radius: q.radius}\n",
    "list_sum_mixed": "params: {a: [1, [1, 2, 3]]}\nobjects:\n  - sphere: {radius: 'sum(a)'}\n",
    # --- strings, comprehensions and list functions
    "string_plus_number": "params: {s: '\"a\" + 1'}\nobjects: []\n",
    "string_unclosed": "params: {s: '\"abc'}\nobjects: []\n",
    "string_unknown_escape": "params: {s: '\"a\\q\"'}\nobjects: []\n",
    "string_compare_number": "params: {s: '\"a\" < 2'}\nobjects: []\n",
    "string_for_number": obj("  - sphere: {radius: 'str(1)'}\n"),
    "string_field_number": obj("  - text: {text: {expr: '1 + 2'}, font: timrom.ttf}\n"),
    "string_field_unknown_key": obj("  - text: {text: {value: 'str(1)'}, font: timrom.ttf}\n"),
    "string_substr_outside": "params: {s: 'substr(\"hello\", 4, 3)'}\nobjects: []\n",
    "string_ord_two": "params: {s: 'ord(\"ab\")'}\nobjects: []\n",
    "string_chr_zero": "params: {s: 'chr(0)'}\nobjects: []\n",
    "string_index_range": "params: {s: '\"abc\"[3]'}\nobjects: []\n",
    "string_function_typo": "params: {s: 'strln(\"abc\")'}\nobjects: []\n",
    "string_too_long": "params: {s: 'format(1, 2000000, 0)'}\nobjects: []\n",
    "comprehension_no_in": "params: {a: '[i for i range(0, 3)]'}\nobjects: []\n",
    "comprehension_over_number": "params: {a: '[i for i in 3]'}\nobjects: []\n",
    "comprehension_let_no_equals": "params: {a: '[j for i in range(0, 3) let j i]'}\nobjects: []\n",
    "comprehension_openscad_spelling": "params: {a: '[for (i = [0:3]) i]'}\nobjects: []\n",
    "comprehension_too_long": "params: {a: '[i for i in range(0, 2000000)]'}\nobjects: []\n",
    "range_step_zero": "params: {a: 'range(0, 3, 0)'}\nobjects: []\n",
    "search_in_number": "params: {a: 'search(1, 2)'}\nobjects: []\n",
    "rands_negative_count": "params: {a: 'rands(0, 1, -2, 7)'}\nobjects: []\n",
    "min_empty_list": "params: {a: 'min([])'}\nobjects: []\n",
    "name_expr_control_char": obj("  - sphere: {radius: 1}\n    name: {expr: 'concat(\"a\", chr(7))'}\n"),
    "name_expr_number": obj("  - sphere: {radius: 1}\n    name: {expr: '1 + 1'}\n"),
    "polygon_paths_not_lists": "objects:\n  - linear_extrude:\n      height: 1\n      profile:\n"
                               "        polygon: {points: [[0, 0], [1, 0], [0, 1]], paths: '[1, 2]'}\n",
    "polygon_points_expression_numbers": "objects:\n  - linear_extrude:\n      height: 1\n"
                                         "      profile:\n        polygon: {points: '[i for i in "
                                         "range(0, 3)]'}\n",
    "repeat_over_number": "objects:\n  - repeat: {i: '2 + 1'}\n    sphere: {radius: i}\n",
    "repeat_mixed_items": "params: {a: [1, [1, 2, 3]]}\nobjects:\n  - repeat: {i: a}\n"
                          "    sphere: {radius: 1}\n",
    "let_builtin_name": "objects:\n  - let: {pi: 3}\n    sphere: {radius: 1}\n",
    "let_bad_value": "objects:\n  - let: {r: 1 +}\n    sphere: {radius: r}\n",
    "import_missing": "import: [not_there.yaml]\nobjects: []\n",
    "import_outside": "import: [../../../etc/passwd]\nobjects: []\n",
    "import_cycle": "import: [import_cycle.yaml]\nobjects: []\n",
    # --- hull, minkowski, clipped_by, isosurface, blob
    "hull_empty": obj("  - hull: []\n"),
    "clipped_by_not_object": obj("  - sphere: {radius: 1}\n    clipped_by: 3\n"),
    "isosurface_unknown_name": obj("  - isosurface: {function: 'x*x + y*y + zz - 1'}\n"),
    "isosurface_vector_function": obj("  - isosurface: {function: 'vlength([x, y, z]) - 1'}\n"),
    "isosurface_rand": obj("  - isosurface: {function: 'x + rand(y)'}\n"),
    "isosurface_python": obj("  - isosurface: {function: '__import__(\"os\").system(\"id\")'}\n"),
    "isosurface_container_cylinder": obj("  - isosurface:\n      function: x\n"
                                         "      contained_by: {cylinder: {base: 0, cap: 1, radius: 1}}\n"),
    "isosurface_missing_function": obj("  - isosurface: {threshold: 1}\n"),
    "blob_cylinder_same_ends": obj("  - blob:\n      components:\n"
                                   "        - cylinder: {base: 1, cap: 1, radius: 1}\n"),
    "blob_unknown_component": obj("  - blob:\n      components:\n"
                                  "        - box: {corner1: 0, corner2: 1}\n"),
    "blob_negative_radius": obj("  - blob:\n      components:\n"
                                "        - sphere: {radius: -2, strength: 1}\n"),
    # --- 2D profiles and sweeps
    "polygon_self_intersecting": obj("  - linear_extrude:\n      height: 1\n      profile:\n"
                                     "        polygon: {points: [[0, 0], [2, 2], [2, 0], [0, 2]]}\n"),
    "polygon_path_index": obj("  - linear_extrude:\n      height: 1\n      profile:\n"
                              "        polygon: {points: [[0, 0], [1, 0], [0, 1]], "
                              "paths: [[0, 1, 3]]}\n"),
    "circle_as_a_solid": obj("  - circle: {radius: 1}\n"),
    "circle_in_3d_csg": obj("  - union:\n      - sphere: {radius: 1}\n      - square: {size: 1}\n"),
    "sphere_in_a_profile": obj("  - linear_extrude:\n      height: 1\n"
                               "      profile: {sphere: {radius: 1}}\n"),
    "rotate_extrude_crosses_axis": obj("  - rotate_extrude:\n      profile:\n"
                                       "        square: {size: [2, 1]}\n"
                                       "        translate: [-1, 0, 0]\n"),
    "rotate_extrude_angle_zero": obj("  - rotate_extrude: {angle: 0, profile: {circle: {radius: 1}}}\n"),
    "linear_extrude_no_height": obj("  - linear_extrude: {profile: {circle: {radius: 1}}}\n"),
    "profile_tilted": obj("  - linear_extrude:\n      height: 1\n"
                          "      profile: {circle: {radius: 1}, rotate: [30, 0, 0]}\n"),
    "offset_r_and_delta": obj("  - linear_extrude:\n      height: 1\n      profile:\n"
                              "        offset: {r: 1, delta: 1, profile: {square: {size: 1}}}\n"),
    "prism_not_closed": obj("  - prism: {height1: 0, height2: 1, spline: cubic,\n"
                            "            points: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]}\n"),
    "prism_bad_spline": obj("  - prism: {height1: 0, height2: 1, spline: bspline,\n"
                            "            points: [[0, 0], [1, 0], [1, 1], [0, 0]]}\n"),
    "lathe_negative_radius": obj("  - lathe: {points: [[0, 0], [-1, 0], [1, 1], [0, 1]]}\n"),
    "sor_heights_not_increasing": obj("  - sor: {points: [[0, 0], [1, 1], [1, 0.5], [0, 2]]}\n"),
    "linear_extrude_too_many_slices": obj("  - linear_extrude: {height: 1, twist: 10, slices: 1e8,\n"
                                          "                     profile: {circle: {radius: 1}}}\n"),
    "circle_definition_as_solid": "define:\n  disc2d: {circle: {radius: 1}}\nobjects:\n"
                                  "  - linear_extrude: {height: 1, profile: {disc2d: }}\n"
                                  "  - disc2d:\n",
    # --- shapes made from data (text, polyhedron, mesh, height_field) and their files
    "polyhedron_not_closed": obj("  - polyhedron:\n      points: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"
                                 "      faces: [[0, 1, 2], [0, 3, 1], [0, 2, 3]]\n"),
    "polyhedron_index_out_of_range": obj("  - polyhedron:\n      points: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
                                         "      faces: [[0, 1, 2], [0, 2, 3]]\n"),
    "polyhedron_faces_disagree": obj("  - polyhedron:\n      points: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"
                                     "      faces: [[0, 1, 2], [0, 1, 3], [0, 3, 2], [1, 2, 3]]\n"),
    "text_font_outside_folder": obj('  - text: {text: "hi", font: ../../examples/text.yaml}\n'),
    "text_font_not_a_font": obj('  - text: {text: "hi", font: text_font_not_a_font.yaml}\n'),
    "text_font_unknown": obj('  - text: {text: "hi", font: arial.ttf}\n'),
    "text_without_font": obj('  - text: {text: "hi"}\n'),
    "text_missing_glyph": obj('  - text: {text: "h\u263a", font: povlogo.ttf}\n'),
    "text_beyond_the_bmp": obj('  - text: {text: "a\\U0001F600", font: timrom.ttf}\n'),
    "text_bad_halign": obj('  - text: {text: "hi", font: timrom.ttf, halign: middle}\n'),
    "mesh_file_missing": obj("  - mesh: {file: nothing_here.stl}\n"),
    "mesh_not_a_mesh_format": obj("  - mesh: {file: mesh_not_a_mesh_format.yaml}\n"),
    "mesh_file_outside_folder": obj("  - mesh: {file: /etc/hostname}\n"),
    "height_field_file_and_function": obj("  - height_field: {file: height_field_file_and_function.yaml, function: x*z}\n"),
    "height_field_function_vector": obj("  - height_field: {function: '[x, 0, z]'}\n"),
    "height_field_function_unknown_name": obj("  - height_field: {function: 'x*y + w'}\n"),
    "height_field_not_png": obj("  - height_field: {file: height_field_not_png.yaml}\n"),
    # --- the scene's default texture, #version, hf_gray_16
    "default_pigment_twice": "default: {pigment: Red, texture: {pigment: Blue}}\n" + obj("  - sphere: {radius: 1}\n"),
    "default_unknown_colour": "default: {pigment: Redd}\n" + obj("  - sphere: {radius: 1}\n"),
    "default_unknown_part": "default: {interior: {ior: 1.5}}\n" + obj("  - sphere: {radius: 1}\n"),
    "version_above_3_7": "version: 3.8\n" + obj("  - sphere: {radius: 1}\n"),
    "hf_gray_16_not_bool": "settings: {hf_gray_16: 16}\n" + obj("  - sphere: {radius: 1}\n"),
    # --- templates' object params
    "object_param_in_expression": "define:\n  T:\n    params: [S]\n    sphere: {radius: S}\n" + obj("  - T: {S: {sphere: {radius: 1}}}\n"),
    "object_param_with_arguments": "define:\n  T:\n    params: [S]\n    S: {radius: 1}\n" + obj("  - T: {S: {sphere: {radius: 1}}}\n"),
    "object_param_given_a_number": "define:\n  T:\n    params: [S]\n    S:\n    rotate: 90*x\n" + obj("  - T: {S: 3}\n"),
    # --- quadrics
    "quadric_without_terms": obj("  - quadric: {squares: [0, 0, 0], constant: 1}\n"),
    "quadric_squares_missing": obj("  - quadric: {constant: -1}\n"),
    "albedo_of_missing_phong": obj("  - sphere: {radius: 1}\n    material: {finish: {diffuse: 0.6, albedo: [phong]}}\n"),
    "diffuse_three_amounts": obj("  - disc: {center: [0, 0, 0], normal: [0, 0, -1], radius: 1}\n"
                                 "    material: {finish: {diffuse: [0.6, 0.3, 0.1]}}\n"),
    "diffuse_back_not_a_number": obj("  - sphere: {radius: 1}\n"
                                     "    material: {finish: {diffuse: [0.6, Red]}}\n"),
    "mm_per_unit_zero": "settings: {mm_per_unit: 0}\n" + obj("  - sphere: {radius: 1}\n"),
    # --- triangles and triangle meshes (triangle, smooth_triangle, mesh2)
    "triangle_no_area": obj("  - triangle: {corner1: [0, 0, 0], corner2: [1, 1, 1], corner3: [2, 2, 2]}\n"),
    "smooth_triangle_zero_normal": obj("  - smooth_triangle: {corner1: [0, 0, 0], normal1: [0, 0, 1],\n"
                                       "      corner2: [1, 0, 0], normal2: [0, 0, 0], corner3: [0, 1, 0], normal3: z}\n"),
    "mesh2_face_not_a_triangle": obj("  - mesh2:\n      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n"
                                     "      faces: [[0, 1, 2, 3]]\n"),
    "mesh2_index_out_of_range": obj("  - mesh2:\n      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]\n"
                                    "      faces: [[0, 1, 2], [0, 2, 3]]\n"),
    "mesh2_normals_count": obj("  - mesh2:\n      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]\n"
                               "      faces: [[0, 1, 2]]\n      normals: [[0, 0, 1]]\n"),
    "mesh2_normal_indices_alone": obj("  - mesh2:\n      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]\n"
                                      "      faces: [[0, 1, 2]]\n      normal_indices: [[0, 0, 0]]\n"),
    "triangle_mesh_of_a_sphere": obj("  - triangle_mesh:\n      triangles:\n        - sphere: {radius: 1}\n"),
    "triangle_mesh_member_moved": obj("  - triangle_mesh:\n      triangles:\n"
                                      "        - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}\n"
                                      "          translate: [1, 0, 0]\n"),
    "julia_quaternion_reciprocal": obj("  - julia_fractal: {parameter: [0.1, 0.2, 0, 0], function: reciprocal}\n"),
    "julia_slice_without_w": obj("  - julia_fractal: {parameter: [0.1, 0.2, 0, 0], slice: [0, 1, 0, 0]}\n"),
    "julia_parameter_three": obj("  - julia_fractal: {parameter: [0.1, 0.2, 0]}\n"),
    "julia_unknown_function": obj("  - julia_fractal: {parameter: [0.1, 0.2, 0, 0], algebra: hypercomplex, function: exp}\n"),
    "mesh2_flat_face": obj("  - mesh2:\n      vertices: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]\n"
                           "      faces: [[0, 1, 2]]\n"),
    # --- per-object tessellation, DXF drawings, OpenSCAD's surface
    "segments_not_whole": obj("  - sphere: {radius: 1}\n    segments: 2.5\n"),
    "fa_zero": obj("  - union:\n      - sphere: {radius: 1}\n    fa: 0\n"),
    "fs_negative": obj("  - cylinder: {base: 0, cap: [0, 1, 0], radius: 1}\n    fs: -1\n"),
    "dxf_layer_missing": obj("  - linear_extrude:\n      height: 1\n"
                             "      profile: {dxf: {file: dxf_layer_missing.dxf, layer: cat}}\n"),
    "dxf_open_loop": obj("  - linear_extrude:\n      height: 1\n"
                         "      profile: {dxf: {file: dxf_open_loop.dxf, layer: cut}}\n"),
    "dxf_not_a_dxf": obj("  - linear_extrude:\n      height: 1\n"
                         "      profile: {dxf: {file: dxf_not_a_dxf.yaml}}\n"),
    "dxf_dim_unknown": "params:\n  w: {dxf_dim: {file: dxf_dim_unknown.dxf, name: width}}\n"
                       "objects: []\n",
    "dxf_as_a_solid": obj("  - dxf: {file: dxf_as_a_solid.dxf}\n"),
    "surface_not_numbers": obj("  - surface: {file: surface_not_numbers.yaml}\n"),
    "surface_one_row": obj("  - surface: {file: surface_one_row.dat}\n"),
}

# Files the cases above read, beside them (tests/test_bad_inputs.py copies `<case>.*`).
_OPEN_LINES = ("  0\nSECTION\n  2\nENTITIES\n"
               "  0\nLINE\n  8\ncut\n 10\n0\n 20\n0\n 11\n1\n 21\n0\n"
               "  0\nLINE\n  8\ncut\n 10\n1\n 20\n0\n 11\n1\n 21\n1\n  0\nENDSEC\n  0\nEOF\n")
DATA = {
    "dxf_layer_missing.dxf": _OPEN_LINES,
    "dxf_open_loop.dxf": _OPEN_LINES,
    "dxf_dim_unknown.dxf": _OPEN_LINES,
    "dxf_as_a_solid.dxf": _OPEN_LINES,
    "surface_one_row.dat": "# one row of heights\n1 2 3 4\n",
}


def main():
    record = "--record" in sys.argv
    path_json = os.path.join(HERE, "expected.json")
    expected = json.load(open(path_json)) if os.path.exists(path_json) else {}
    for name, text in CASES.items():
        data = text if isinstance(text, bytes) else text.encode()
        with open(os.path.join(HERE, name + ".yaml"), "wb") as f:
            f.write(data)
    for name, text in DATA.items():
        with open(os.path.join(HERE, name), "w", encoding="utf-8") as f:
            f.write(text)
    if record:
        root = os.path.dirname(os.path.dirname(HERE))
        for name in CASES:
            r = subprocess.run([sys.executable, "-m", "gencompile.cli", f"tests/bad/{name}.yaml",
                                "-o", "-"], capture_output=True, text=True, cwd=root)
            first = r.stderr.splitlines()[0] if r.stderr else ""
            prefix = f"tests/bad/{name}.yaml:"
            expected[name] = first[len(prefix):] if first.startswith(prefix) else first
            if r.returncode != 2:
                print(f"{name}: exit {r.returncode}: {r.stderr[-500:]}")
        with open(path_json, "w") as f:
            json.dump(dict(sorted(expected.items())), f, indent=1)
            f.write("\n")
    print(f"{len(CASES)} cases")


if __name__ == "__main__":
    main()
