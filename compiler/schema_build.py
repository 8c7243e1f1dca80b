"""The scene language's JSON Schema, generated: the object kinds from the kind registry,
the rest (document, materials, camera, lights) declared here.

    .venv/bin/python -m gencompile.schema_build --write    # regenerate schemas/scene.schema.json

tests/test_kinds.py checks that the checked-in file equals what this generates.
"""
from __future__ import annotations

import json
import os
import sys

from . import kinds, looks_schema, patterns

DOCUMENT = {'$schema': 'https://json-schema.org/draft/2020-12/schema',
 '$id': 'https://gencompile.invalid/schemas/scene.schema.json',
 'title': 'gencompile scene',
 'description': 'A generative 3D scene for gencompile.',
 'type': 'object',
 'properties': {'params': {'type': 'object',
                           'additionalProperties': {'if': {'type': 'object'},
                                                    'then': {
                                                        'if': {'anyOf': [
                                                            {'required': ['dxf_dim']},
                                                            {'required': ['dxf_cross']}]},
                                                        'then': {'$ref': '#/$defs/dxf_value'},
                                                        'else': {'$ref': '#/$defs/param_control'}},
                                                    'else': {'$ref': '#/$defs/data'}},
                           'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$',
                                             'maxLength': 200},
                           'description': 'Named numbers or vectors; override with --set '
                                          'name=value. {value, min, max, step} also gives '
                                          "the range of the param's slider in `gencompile "
                                          'preview`.'},
                'camera': {'$ref': '#/$defs/camera'},
                'lights': {'type': 'array', 'items': {'$ref': '#/$defs/light'}},
                'settings': {'type': 'object',
                             'properties': {'max_trace_level': {'anyOf': [{'type': 'integer',
                                                                           'minimum': 1,
                                                                           'maximum': 256},
                                                                          {'$ref': '#/$defs/expression'}]},
                                            'assumed_gamma': {'$ref': '#/$defs/number'},
                                            'ambient_light': {'$ref': '#/$defs/color'},
                                            'radiosity': {'anyOf': [{'type': 'string'},
                                                                    {'type': 'object',
                                                                     'properties': {'preset': {'type': 'string'},
                                                                                    'pretrace_start': {'$ref': '#/$defs/number'},
                                                                                    'pretrace_end': {'$ref': '#/$defs/number'},
                                                                                    'count': {'$ref': '#/$defs/number'},
                                                                                    'nearest_count': {'$ref': '#/$defs/number'},
                                                                                    'error_bound': {'$ref': '#/$defs/number'},
                                                                                    'recursion_limit': {'$ref': '#/$defs/number'},
                                                                                    'low_error_factor': {'$ref': '#/$defs/number'},
                                                                                    'gray_threshold': {'$ref': '#/$defs/number'},
                                                                                    'minimum_reuse': {'$ref': '#/$defs/number'},
                                                                                    'brightness': {'$ref': '#/$defs/number'},
                                                                                    'adc_bailout': {'$ref': '#/$defs/number'}},
                                                                     'additionalProperties': False}]}},
                             'additionalProperties': False},
                'environment': {'type': 'object',
                                'properties': {'background': {'$ref': '#/$defs/color'},
                                               'fog': {'type': 'object',
                                                       'properties': {'distance': {'$ref': '#/$defs/number'},
                                                                      'color': {'$ref': '#/$defs/color'},
                                                                      'type': {'enum': ['constant',
                                                                                        'ground']},
                                                                      'offset': {'$ref': '#/$defs/number'},
                                                                      'alt': {'$ref': '#/$defs/number'},
                                                                      'turbulence': {'$ref': '#/$defs/vector'},
                                                                      'up': {'$ref': '#/$defs/vector'}},
                                                       'required': ['distance', 'color'],
                                                       'additionalProperties': False}},
                                'additionalProperties': False},
                'default': {'type': 'object',
                            'properties': {'finish': {'$ref': '#/$defs/finish'}},
                            'additionalProperties': False},
                'materials': {'type': 'object',
                              'additionalProperties': {'$ref': '#/$defs/material'},
                              'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$',
                                                'maxLength': 200}},
                'define': {'type': 'object',
                           'additionalProperties': {'$ref': '#/$defs/definition'},
                           'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$',
                                             'maxLength': 200}},
                'objects': {'type': 'array', 'items': {'$ref': '#/$defs/node'}}},
 'required': ['objects'],
 'additionalProperties': False}

DEFS_BEFORE_NODE = {'expression': {'title': 'expression',
                'type': 'string',
                'minLength': 1,
                'description': 'An expression: numbers, + - * / ^ %, comparisons, x y z, '
                               'pi, params, loop variables and functions such as sin(t).'},
 'number': {'title': 'number or expression',
            'anyOf': [{'type': 'number'}, {'$ref': '#/$defs/expression'}]},
 'dxf_value': {'title': 'a number read from a DXF drawing',
               'type': 'object',
               'properties': {
                   'dxf_dim': {'type': 'object',
                               'properties': {'file': {'type': 'string', 'minLength': 1},
                                              'name': {'type': 'string'},
                                              'layer': {'type': 'string'},
                                              'origin': {'$ref': '#/$defs/vector2'},
                                              'scale': {'$ref': '#/$defs/number'}},
                               'required': ['file'], 'additionalProperties': False,
                               'description': "OpenSCAD's dxf_dim: the value of the "
                                              'dimension called name.'},
                   'dxf_cross': {'type': 'object',
                                 'properties': {'file': {'type': 'string', 'minLength': 1},
                                                'layer': {'type': 'string'},
                                                'origin': {'$ref': '#/$defs/vector2'},
                                                'scale': {'$ref': '#/$defs/number'}},
                                 'required': ['file'], 'additionalProperties': False,
                                 'description': "OpenSCAD's dxf_cross: [x, y] where the "
                                                "layer's first two lines cross."}},
               'minProperties': 1, 'maxProperties': 1, 'additionalProperties': False},
 'param_control': {'title': 'param with a range',
                   'type': 'object',
                   'properties': {'value': {'$ref': '#/$defs/number'},
                                  'min': {'type': 'number'},
                                  'max': {'type': 'number'},
                                  'step': {'type': 'number', 'exclusiveMinimum': 0}},
                   'required': ['value'],
                   'additionalProperties': False,
                   'description': "A param's value with the range (and step) of its slider "
                                  'in the preview.'},
 'vector': {'title': 'vector ([x, y, z] or an expression)',
            'anyOf': [{'type': 'array',
                       'items': {'$ref': '#/$defs/number'},
                       'minItems': 3,
                       'maxItems': 3},
                      {'type': 'number'},
                      {'$ref': '#/$defs/expression'}]},
 'value': {'title': 'number, vector [x, y, z] or expression',
           'anyOf': [{'type': 'number'},
                     {'type': 'array',
                      'items': {'$ref': '#/$defs/number'},
                      'minItems': 3,
                      'maxItems': 3},
                     {'$ref': '#/$defs/expression'}]},
 'color': {'title': 'colour (a name such as White, an expression such as White*0.6, or [r, '
                    'g, b])',
           'anyOf': [{'type': 'array',
                      'items': {'$ref': '#/$defs/number'},
                      'minItems': 3,
                      'maxItems': 5},
                     {'$ref': '#/$defs/expression'}]},
 'transform_step': {'title': 'transform step',
                    'type': 'object',
                    'minProperties': 1,
                    'maxProperties': 1,
                    'properties': {'translate': {'$ref': '#/$defs/vector'},
                                   'rotate': {'$ref': '#/$defs/vector'},
                                   'scale': {'$ref': '#/$defs/vector'},
                                   'matrix': {'$ref': '#/$defs/matrix'}},
                    'additionalProperties': False},
 'matrix': {'title': 'matrix (12 numbers, POV-Ray order)',
            'type': 'array',
            'items': {'$ref': '#/$defs/number'},
            'minItems': 12,
            'maxItems': 12},
 'pattern_transforms': {'translate': {'$ref': '#/$defs/vector'},
                        'rotate': {'$ref': '#/$defs/vector'},
                        'scale': {'$ref': '#/$defs/vector'},
                        'transform': {'type': 'array',
                                      'items': {'$ref': '#/$defs/transform_step'}}},
 'finish': {'title': 'finish (a library name such as F_MetalE, or a mapping)',
            'anyOf': [{'type': 'string'},
                      {'type': 'object',
                       'properties': {'base': {'type': 'string'},
                                      'ambient': {'$ref': '#/$defs/number'},
                                      'diffuse': {'$ref': '#/$defs/number'},
                                      'specular': {'$ref': '#/$defs/number'},
                                      'roughness': {'$ref': '#/$defs/number'},
                                      'brilliance': {'$ref': '#/$defs/number'},
                                      'reflection': {'$ref': '#/$defs/number'},
                                      'metallic': {'type': 'boolean'},
                                      'phong': {'$ref': '#/$defs/number'},
                                      'emission': {'$ref': '#/$defs/number'},
                                      'phong_size': {'$ref': '#/$defs/number'}},
                       'additionalProperties': False}]},
 'range': {'title': 'loop range ({from, to, step} or {from, to, count} or a list of '
                    'values)',
           'anyOf': [{'type': 'object',
                      'properties': {'from': {'$ref': '#/$defs/number'},
                                     'to': {'$ref': '#/$defs/number'},
                                     'step': {'$ref': '#/$defs/number'},
                                     'count': {'$ref': '#/$defs/number'}},
                      'required': ['from', 'to'],
                      'additionalProperties': False},
                     {'type': 'array',
                      'items': {'$ref': '#/$defs/data'},
                      'minItems': 1},
                     {'$ref': '#/$defs/expression'}]},
 'node_list': {'type': 'array', 'items': {'$ref': '#/$defs/node'}, 'minItems': 1}}

DEFS_AFTER_NODE = {'definition': {'title': 'definition (an object, or a template with params)',
                'type': 'object'},
 'camera': {'type': 'object',
            'properties': {'type': {'enum': ['perspective', 'orthographic', 'fisheye']},
                           'location': {'$ref': '#/$defs/vector'},
                           'look_at': {'$ref': '#/$defs/vector'},
                           'angle': {'$ref': '#/$defs/number'},
                           'up': {'$ref': '#/$defs/vector'},
                           'right': {'$ref': '#/$defs/vector'},
                           'sky': {'$ref': '#/$defs/vector'},
                           'rotate': {'$ref': '#/$defs/vector'},
                           'translate': {'$ref': '#/$defs/vector'},
                           'transform': {'type': 'array',
                                         'items': {'$ref': '#/$defs/transform_step'}},
                           'normal': {'$ref': '#/$defs/normal'}},
            'additionalProperties': False},
 'light': {'type': 'object',
           'properties': {'location': {'$ref': '#/$defs/vector'},
                          'color': {'$ref': '#/$defs/color'},
                          'shadowless': {'type': 'boolean'},
                          'spotlight': {'type': 'object',
                                        'properties': {'point_at': {'$ref': '#/$defs/vector'},
                                                       'radius': {'$ref': '#/$defs/number'},
                                                       'falloff': {'$ref': '#/$defs/number'},
                                                       'tightness': {'$ref': '#/$defs/number'}},
                                        'required': ['point_at'],
                                        'additionalProperties': False}},
           'required': ['location'],
           'additionalProperties': False}}

# The generator, conditions and modifiers an object may carry besides its kind.
CONTROL = {'if': {'$ref': '#/$defs/number'},
 'then': {'$ref': '#/$defs/node'},
 'else': {'$ref': '#/$defs/node'},
 'repeat': {'type': 'object',
            'minProperties': 1,
            'additionalProperties': {'$ref': '#/$defs/range'},
            'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$', 'maxLength': 200},
            'description': 'Loop variables, outermost first: the object is made once per '
                           'value.'}}

NAME_MAX = 200          # characters in an object's name (also one an expression gives)
NAME_FORBIDDEN = "\u0000-\u001f\u007f-\u009f\u2028\u2029"
MODIFIERS = {'translate': {'$ref': '#/$defs/vector'},
 'rotate': {'$ref': '#/$defs/vector'},
 'scale': {'$ref': '#/$defs/vector'},
 'matrix': {'$ref': '#/$defs/matrix'},
 'transform': {'type': 'array', 'items': {'$ref': '#/$defs/transform_step'}},
 'material': {'$ref': '#/$defs/material'},
 'hollow': {'type': 'boolean'},
 'no_shadow': {'type': 'boolean'},
 'segments': {'$ref': '#/$defs/number',
              'description': "Segments per full circle for this object and those in it "
                             "(OpenSCAD's $fn; 0: use fa and fs); meshes and mesh2 only."},
 'fa': {'$ref': '#/$defs/number',
        'description': "The largest angle of one segment, in degrees (OpenSCAD's $fa), "
                       "for this object and those in it."},
 'fs': {'$ref': '#/$defs/number',
        'description': "The longest segment, in scene units (OpenSCAD's $fs), for this "
                       "object and those in it."},
 'clipped_by': {'anyOf': [{'$ref': '#/$defs/node'}, {'$ref': '#/$defs/node_list'}],
                'description': 'Keeps only the part of the object inside these objects (all '
                               'of them); POV-Ray leaves the cut open, meshes are closed.'},
 'bounded_by': {'anyOf': [{'$ref': '#/$defs/node'}, {'$ref': '#/$defs/node_list'}],
                'description': "POV-Ray's bounding hint: objects that contain this one "
                               '(meshes: clipped by them, as clipped_by).'},
 'name': {'anyOf': [{'type': 'string',
                    'pattern': '^[^\\u0000-\\u001f\\u007f-\\u009f\\u2028\\u2029]*$',
                    'maxLength': NAME_MAX},
                   {'type': 'object', 'properties': {'expr': {'type': 'string', 'minLength': 1}},
                    'required': ['expr'], 'additionalProperties': False}],
          'description': "The object's name in mesh outputs and reports: one line of text, "
                         'no control characters; or {expr: EXPRESSION} giving one.'}}

# Finishes, interiors, media, lights, cameras, environment and settings: gencompile.looks_schema.
looks_schema.apply(DOCUMENT, DEFS_BEFORE_NODE, DEFS_AFTER_NODE, MODIFIERS)

CALL = {'anyOf': [{'type': 'object'}, {'type': 'null'}],
 'description': 'a call of a definition, with its arguments',
 'title': 'call of a definition (a mapping of its arguments, or nothing)'}

NODE = {'title': 'object',
 'type': 'object',
 'description': "One object: exactly one kind key (a primitive, a CSG operation, 'if' or "
                'the name of a definition) and optional modifiers.'}

VECTOR2 = {"title": "2D vector ([x, y], or a number or expression for both)",
           "anyOf": [{"type": "array", "items": {"$ref": "#/$defs/number"},
                      "minItems": 2, "maxItems": 2},
                     {"type": "number"}, {"$ref": "#/$defs/expression"}]}

NAME_PATTERN = "[A-Za-z_][A-Za-z0-9_]*"


# The language's own sections beside the scene's: imports, user functions (issue 12).
LIBRARY_PROPERTIES = {
    'import': {'type': 'array', 'items': {'type': 'string', 'minLength': 1, 'maxLength': 4096},
               'description': 'YAML files whose define, materials, functions and params '
                              'join this file\'s (paths relative to this file).'},
    'functions': {'type': 'object',
                  'additionalProperties': {'$ref': '#/$defs/function'},
                  'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$', 'maxLength': 200},
                  'description': 'User functions, callable in any expression: '
                                 '{f: {params: [x, y], let: {...}, value: expression}}.'}}

DATA_DEFS = {
    'data': {'title': 'number, expression, list or mapping of them',
             'anyOf': [{'type': 'number'}, {'$ref': '#/$defs/expression'},
                       {'type': 'array', 'items': {'$ref': '#/$defs/data'}},
                       {'type': 'object', 'additionalProperties': {'$ref': '#/$defs/data'},
                        'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$',
                                          'maxLength': 200}}]},
    'let': {'type': 'object', 'additionalProperties': {'$ref': '#/$defs/data'},
            'propertyNames': {'pattern': '^[A-Za-z_][A-Za-z0-9_]*$', 'maxLength': 200},
            'description': 'Local names, each may use the ones before it.'},
    'function': {'title': 'user function',
                 'type': 'object',
                 'properties': {'params': {'type': 'array', 'items': {
                                    'type': 'string', 'pattern': '^[A-Za-z_][A-Za-z0-9_]*$',
                                    'maxLength': 200}},
                                'let': {'$ref': '#/$defs/let'},
                                'value': {'$ref': '#/$defs/number'}},
                 'required': ['value'],
                 'additionalProperties': False}}


def node_schema() -> dict:
    """The object node: one property per kind, then control keys and modifiers."""
    props = {name: k.schema() for name, k in kinds.KINDS.items()}
    props.update(CONTROL)
    props["let"] = {"$ref": "#/$defs/let"}
    props.update(MODIFIERS)
    reserved = "|".join(props)
    out = dict(NODE)
    out["properties"] = props
    out["patternProperties"] = {f"^(?!({reserved})$){NAME_PATTERN}$": CALL}
    out["additionalProperties"] = False
    return out


def scene_schema() -> dict:
    """The whole schema (draft 2020-12) as a dict."""
    defs = dict(DEFS_BEFORE_NODE)
    if any(f.type in ("vector2", "points2") for k in kinds.KINDS.values() for f in k.fields):
        defs["vector2"] = VECTOR2
    defs.update(DATA_DEFS)
    defs["node"] = node_schema()
    defs.update(DEFS_AFTER_NODE)
    defs.update(patterns.schema_defs())      # pigment, normal, material, warp, image_map
    looks_schema.apply_to_material(defs)     # a material's interior
    defs.setdefault("vector2", VECTOR2)
    doc = dict(DOCUMENT)
    doc["properties"] = dict(DOCUMENT["properties"], **LIBRARY_PROPERTIES)
    library = {k: v for k, v in doc["properties"].items()
               if k in ("import", "params", "define", "materials", "functions")}
    defs["library"] = {"title": "imported file", "type": "object", "properties": library,
                       "additionalProperties": False,
                       "description": "A file another imports: its define, materials, "
                                      "functions, params and its own imports."}
    doc["$defs"] = defs
    return doc


def schema_text() -> str:
    """The schema as the checked-in file holds it."""
    return json.dumps(scene_schema(), indent=2, ensure_ascii=False) + "\n"


def checked_in_path() -> str:
    return os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                        "schemas", "scene.schema.json")


if __name__ == "__main__":
    if sys.argv[1:] == ["--write"]:
        with open(checked_in_path(), "w", encoding="utf-8") as f:
            f.write(schema_text())
    else:
        sys.stdout.write(schema_text())
