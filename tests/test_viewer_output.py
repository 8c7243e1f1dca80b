"""What makes glTF and OBJ look right in viewers (issue 13): vertex normals, doubleSided
where the camera is inside, lights in physical units, per-instance colours kept
instanced, shared meshes, one-material merges unioned, the user's names on nodes."""
import math
import os
import struct

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile.backends import gltf

from conftest import EXAMPLES, ROOT

THESIS = os.path.join(ROOT, "examples", "thesis")


def compile_text(text, target, options=None):
    return gencompile.compile(gencompile.load_string(text, "t.yaml"), target, options=options)


def glb_parts(data: bytes):
    """(JSON document, binary chunk) of a glb."""
    import json
    n = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + n])
    return doc, data[20 + n + 8:]


def accessor(doc, blob, index) -> np.ndarray:
    """An accessor's elements (float32 or uint32, or normalized bytes read as floats)."""
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    dtype = {5126: np.float32, 5125: np.uint32, 5120: np.int8}[a["componentType"]]
    stride = view.get("byteStride", width * np.dtype(dtype).itemsize) // np.dtype(dtype).itemsize
    raw = np.frombuffer(blob, dtype=dtype, count=a["count"] * stride,
                        offset=view["byteOffset"] + a.get("byteOffset", 0))
    rows = raw.reshape(a["count"], stride)[:, :width]
    if a.get("normalized"):
        rows = np.maximum(rows / np.iinfo(dtype).max, -1.0)
    return rows if width > 1 else rows[:, 0]


def normals_cost(glb: bytes) -> tuple:
    """(bytes the normals add to a glb, the glb's size without them), from its accessors:
    the NORMAL accessors' buffer views, and the positions written more than once (split
    along creases) in each geometry (the POSITION accessors of one mesh's primitives)."""
    doc, blob = glb_parts(glb)
    normal_views, geometries, repeated = set(), set(), 0
    for m in doc.get("meshes", []):
        positions = tuple(dict.fromkeys(   # a shared accessor is written once
            p["attributes"]["POSITION"] for p in m["primitives"]))
        normal_views |= {doc["accessors"][p["attributes"]["NORMAL"]]["bufferView"]
                         for p in m["primitives"] if "NORMAL" in p["attributes"]}
        if positions not in geometries:
            geometries.add(positions)
            p = np.concatenate([accessor(doc, blob, k) for k in positions])
            repeated += 12 * (len(p) - len(np.unique(p, axis=0)))
    added = sum(doc["bufferViews"][v]["byteLength"] for v in normal_views) + repeated
    return added, len(glb) - added


def example_glb(name):
    folder = THESIS if name.startswith("fig") else os.path.join(ROOT, "examples")
    return gencompile.compile(os.path.join(folder, name + ".yaml"), "glb")


# ---------------------------------------------------------------- normals


def test_sphere_normals_are_exact_and_box_creases_stay_sharp():
    doc, blob = glb_parts(compile_text(
        "objects:\n  - sphere: {center: [1, 2, 3], radius: 2}\n"
        "  - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}\n    translate: [5, 0, 0]\n", "glb"))
    assert "KHR_mesh_quantization" in doc["extensionsRequired"]   # byte normals
    (sphere,), (box,) = ([p["attributes"] for p in m["primitives"]] for m in doc["meshes"])
    p, n = accessor(doc, blob, sphere["POSITION"]), accessor(doc, blob, sphere["NORMAL"])
    centre = np.array([1, 2, -3])                 # glTF's z is POV-Ray's -z
    exact = (p - centre) / np.linalg.norm(p - centre, axis=1, keepdims=True)
    cos = np.sum(n * exact, axis=1) / np.linalg.norm(n, axis=1)
    assert np.degrees(np.arccos(np.clip(cos, -1, 1))).max() < 0.5   # bytes: within 0.5 deg
    assert np.abs(np.linalg.norm(n, axis=1) - 1).max() < 0.00674     # the validator's bound
    # the box is all flat faces: no normals (viewers shade it flat), each corner once
    assert "NORMAL" not in box and len(accessor(doc, blob, box["POSITION"])) == 8


def test_csg_edges_are_sharp_and_curved_parts_smooth():
    doc, blob = glb_parts(compile_text(
        "objects:\n  - difference:\n      - cylinder: {base: [0, 0, 0], cap: [0, 2, 0], radius: 1}\n"
        "      - box: {corner1: [0, 1, -2], corner2: [2, 3, 2]}\n", "glb"))
    curved, flat = (p["attributes"] for p in doc["meshes"][0]["primitives"])
    p, n = accessor(doc, blob, curved["POSITION"]), accessor(doc, blob, curved["NORMAL"])
    # the wall is smooth, its normals horizontal; at the bottom rim, radial
    assert np.abs(n[:, 1]).max() < 0.01
    rim = (np.abs(p[:, 1]) < 1e-6) & (np.abs(np.linalg.norm(p[:, [0, 2]], axis=1) - 1) < 1e-6)
    radial = p * [1, 0, 1]
    assert rim.sum() > 8 and np.abs(n[rim] - radial[rim]).max() < 0.01
    # the bottom cap and the cut's faces are flat: no normals, so the edges stay sharp
    assert "NORMAL" not in flat
    q = accessor(doc, blob, flat["POSITION"])
    assert len(q) == len(np.unique(q, axis=0))      # welded: one vertex per position
    assert np.sum(np.abs(q[:, 1]) < 1e-6) >= rim.sum() and np.any(np.abs(q[:, 1] - 1) < 1e-6)


def test_flat_and_curved_faces_share_one_position_accessor():
    # a cylinder: its wall is smooth, its caps flat; the rims are written once, not once
    # per primitive, and the caps' faces still close the solid
    data = compile_text("objects:\n  - cylinder: {base: [0, 0, 0], cap: [0, 2, 0], radius: 1}\n",
                        "glb")
    doc, blob = glb_parts(data)
    curved, flat = doc["meshes"][0]["primitives"]
    assert "NORMAL" in curved["attributes"] and "NORMAL" not in flat["attributes"]
    assert curved["attributes"]["POSITION"] == flat["attributes"]["POSITION"]
    p = accessor(doc, blob, curved["attributes"]["POSITION"])
    assert len(p) == len(np.unique(p, axis=0))
    caps = accessor(doc, blob, flat["indices"])
    assert np.unique(caps).size == len(p)       # every position is on a cap's rim
    mesh = trimesh.load(trimesh.util.wrap_as_stream(data), file_type="glb", force="mesh")
    mesh.merge_vertices(merge_norm=True)
    k = len(p) // 2                               # segments
    area = k / 2 * math.sin(2 * math.pi / k)      # the polygon inscribed in the unit circle
    assert mesh.is_watertight and mesh.volume == pytest.approx(2 * area, rel=1e-6)


def test_a_mirrored_solid_keeps_smooth_normals():
    # scale -1 mirrors the torus; manifold3d alone gives each triangle corner its own normal
    doc, blob = glb_parts(compile_text(
        "objects:\n  - torus: {major: 1, minor: 0.3}\n    scale: [1, 1, -1]\n", "glb"))
    (curved,) = [p["attributes"] for p in doc["meshes"][0]["primitives"] if "NORMAL" in p["attributes"]]
    p = accessor(doc, blob, curved["POSITION"])
    assert len(p) == len(np.unique(p, axis=0))      # one vertex per position: smooth


def test_obj_has_vertex_normals_on_every_face():
    out = compile_text("objects:\n  - sphere: {radius: 1}\n", "obj", {"stem": "s"})
    text = out["s.obj"].decode()
    v = text.count("\nv "), text.count("\nvn ")
    assert v[0] == v[1] > 0
    faces = [ln for ln in text.splitlines() if ln.startswith("f ")]
    assert faces and all("//" in ln for ln in faces)
    mesh = trimesh.load(trimesh.util.wrap_as_stream(out["s.obj"]), file_type="obj",
                        process=False)
    assert np.abs(np.linalg.norm(mesh.vertex_normals, axis=1) - 1).max() < 1e-5


def test_normals_add_at_most_two_fifths_to_any_examples_glb():
    ratios = {}
    for ex in EXAMPLES:
        added, without = normals_cost(gencompile.compile(os.path.join(ROOT, ex), "glb"))
        ratios[os.path.basename(ex)] = added / without
    over = {k: round(v, 3) for k, v in ratios.items() if v > 0.40}
    assert not over, {k: round(v, 3) for k, v in sorted(ratios.items())}


# ---------------------------------------------------------------- double-sided


def test_double_sided_where_the_camera_is_inside():
    doc, _ = glb_parts(example_glb("radiosity"))
    sided = {m["name"]: m.get("doubleSided", False) for m in doc["materials"]}
    room = doc["nodes"][doc["scenes"][0]["nodes"][0]]
    assert room["name"] == "object0"
    material = doc["meshes"][room["mesh"]]["primitives"][0]["material"]
    assert doc["materials"][material].get("doubleSided") is True
    assert sum(sided.values()) == 1                 # the spheres and wall slabs are not
    doc, _ = glb_parts(example_glb("fig18"))        # the star sphere around the camera
    (stars,) = [n for n in doc["nodes"] if n["name"] == "stars"]
    assert doc["materials"][doc["meshes"][stars["mesh"]]["primitives"][0]["material"]][
        "doubleSided"] is True
    doc, _ = glb_parts(example_glb("fig03"))
    assert "doubleSided" not in doc["materials"][0]


# ---------------------------------------------------------------- lights


def test_light_intensity_gives_povrays_illuminance_at_the_objects():
    doc, _ = glb_parts(example_glb("fig03"))        # light at (0, 400, -5), sphere at 0
    (light,) = doc["extensions"]["KHR_lights_punctual"]["lights"]
    d2 = 400 ** 2 + 5 ** 2
    # illuminance I/d^2 shaded as albedo/pi: pi * 0.6 (POV-Ray's default diffuse) * d^2
    assert light["intensity"] == pytest.approx(math.pi * 0.6 * d2, rel=1e-6)
    doc, _ = glb_parts(compile_text(
        "default: {finish: {diffuse: 0.9}}\nlights:\n  - {location: [0, 10, 0], "
        "color: White*0.5}\nobjects:\n  - sphere: {radius: 1}\n", "glb"))
    (light,) = doc["extensions"]["KHR_lights_punctual"]["lights"]
    assert light["intensity"] == pytest.approx(math.pi * 0.9 * 0.5 * 100, rel=1e-6)
    assert light["color"] == [1, 1, 1]


def test_background_and_ambient_light_are_kept_as_scene_extras():
    doc, _ = glb_parts(example_glb("fig14"))
    assert doc["scenes"][0]["extras"]["background"] == [1, 1, 1]
    assert doc["scenes"][0]["extras"]["ambient"] == [0.1, 0.1, 0.1]   # POV-Ray's ambient
    doc, _ = glb_parts(example_glb("radiosity"))
    assert doc["scenes"][0]["extras"]["ambient_light"] == [0, 0, 0]
    assert doc["scenes"][0]["extras"]["ambient"] == [0, 0, 0]
    doc, _ = glb_parts(compile_text(
        "settings: {ambient_light: [1, 0.5, 0]}\ndefault: {finish: {ambient: 0.2}}\n"
        "objects:\n  - sphere: {radius: 1}\n", "glb"))
    assert doc["scenes"][0]["extras"]["ambient"] == [0.2, 0.1, 0]


def test_lights_are_scaled_to_the_lit_objects_not_to_a_self_lit_sky():
    # fig18: the star sphere (radius 950, self-lit) would put the box's centre at the
    # origin; the lights are scaled to the pyramid's box, whose centre is (0, 2.5, 0)
    doc, _ = glb_parts(example_glb("fig18"))
    white = doc["extensions"]["KHR_lights_punctual"]["lights"][1]   # at (-20, 20, 0)
    assert white["intensity"] == pytest.approx(math.pi * 0.6 * (20 ** 2 + 17.5 ** 2), rel=1e-3)


def test_matte_materials_have_no_highlight():
    doc, _ = glb_parts(example_glb("fig03"))
    assert doc["materials"][0]["extensions"]["KHR_materials_specular"]["specularFactor"] == 0
    doc, _ = glb_parts(example_glb("fig04"))       # chrome: a metal, untouched
    assert "extensions" not in doc["materials"][0]


# ---------------------------------------------------------------- instancing


def test_many_colours_stay_instanced_with_colour_per_instance():
    data = example_glb("modulated_wave")
    assert len(data) < 3_000_000
    doc, blob = glb_parts(data)
    assert doc["extensionsRequired"] == ["EXT_mesh_gpu_instancing", "KHR_mesh_quantization"]
    counts = []
    for n in doc["nodes"]:
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        if ext:
            colours = accessor(doc, blob, ext["attributes"]["_COLOR_0"])
            counts.append(len(colours))
    assert counts == [4001, 10001]
    assert len(doc["meshes"]) == 2


def test_few_colours_become_one_mesh_per_colour_without_gpu_instancing():
    doc, blob = glb_parts(compile_text(
        "objects:\n  - repeat: {i: {from: 0, to: 5}}\n    sphere: {center: [i, 0, 0], "
        "radius: 0.3}\n    material: {pigment: \"if(i % 2, [1, 0, 0], [0, 0, 1])\"}\n", "glb"))
    assert doc["extensionsRequired"] == ["KHR_mesh_quantization"]   # the normals' bytes
    assert len(doc["meshes"]) == 2 and len(doc["materials"]) == 2
    geometry = {m["primitives"][0]["attributes"]["POSITION"] for m in doc["meshes"]}
    assert len(geometry) == 1                         # one geometry, two materials
    nodes = [n for n in doc["nodes"] if n["name"].startswith("object0[")]
    assert [n["name"] for n in nodes] == [f"object0[{k}]" for k in range(6)]
    colour = [doc["materials"][doc["meshes"][n["mesh"]]["primitives"][0]["material"]]
              ["pbrMetallicRoughness"]["baseColorFactor"][:3] for n in nodes]
    assert colour[0] == [0, 0, 1] and colour[1] == [1, 0, 0]


def test_fig14_cones_share_one_unit_cone():
    doc, blob = glb_parts(example_glb("fig14"))
    assert len(doc["meshes"]) == 2                    # spheres and cones
    (group,) = [n for n in doc["nodes"] if n["name"] == "object3"]
    spheres, cones = (doc["nodes"][k] for k in group["children"])
    assert cones["name"] == "object3.1" and len(cones["children"]) == 201
    assert {doc["nodes"][k]["mesh"] for k in cones["children"]} == {1}
    # instance 100: c = 1, base (sin(pi)sin(2pi), sin(4pi), sin(2pi)) ~ 0, cap (0, 0.1, 0)
    node = doc["nodes"][cones["children"][100]]
    attrs = doc["meshes"][1]["primitives"][0]["attributes"]
    p = accessor(doc, blob, attrs["POSITION"]).astype(float)
    m = trimesh.transformations.compose_matrix(
        scale=node.get("scale", [1, 1, 1]),
        angles=trimesh.transformations.euler_from_quaternion(
            np.roll(node.get("rotation", [0, 0, 0, 1]), 1)),
        translate=node.get("translation", [0, 0, 0]))
    placed = p @ m[:3, :3].T + m[:3, 3]
    assert placed[:, 1].max() == pytest.approx(0.1, abs=1e-6)
    assert np.abs(placed[:, [0, 2]]).max() == pytest.approx(0.01, abs=1e-4)


def test_cones_of_varying_axis_and_radius_are_placed_like_the_real_ones():
    text = ("objects:\n  - repeat: {i: {from: 1, to: 4}}\n    cone: {base: [i, 0, 0], "
            "base_radius: 0.1*i, cap: [i, i, 1], cap_radius: 0.05*i}\n")
    doc, _ = glb_parts(compile_text(text, "glb"))
    assert len(doc["meshes"]) == 1
    placed = trimesh.load(trimesh.util.wrap_as_stream(compile_text(text, "glb")),
                          file_type="glb", force="mesh")
    single = [compile_text(f"objects:\n  - cone: {{base: [{i}, 0, 0], base_radius: {0.1 * i},"
                           f" cap: [{i}, {i}, 1], cap_radius: {0.05 * i}}}\n", "glb")
              for i in range(1, 5)]
    volume = sum(trimesh.load(trimesh.util.wrap_as_stream(d), file_type="glb",
                              force="mesh").volume for d in single)
    assert placed.volume == pytest.approx(volume, rel=1e-6)   # float32 positions


# ---------------------------------------------------------------- merge and names


def test_merge_of_one_material_is_one_unioned_mesh_in_glb_and_obj():
    doc, blob = glb_parts(example_glb("features"))
    merged = [n for n in doc["nodes"] if n["name"] == "object1"]
    assert len(merged) == 1 and "mesh" in merged[0] and "children" not in merged[0]
    vertices, faces = [], []
    for p in doc["meshes"][merged[0]["mesh"]]["primitives"]:   # curved and flat faces
        faces.append(accessor(doc, blob, p["indices"]).reshape(-1, 3) + sum(map(len, vertices)))
        vertices.append(accessor(doc, blob, p["attributes"]["POSITION"]))
    geom = trimesh.Trimesh(np.concatenate(vertices), np.concatenate(faces))
    geom.merge_vertices(merge_norm=True)                       # one vertex per position
    sphere, cylinder = 4 / 3 * math.pi * 0.8 ** 3, math.pi * 0.3 ** 2 * 2.4
    assert geom.is_watertight and geom.volume < 0.95 * (sphere + cylinder)
    out = gencompile.compile(os.path.join(ROOT, "examples", "features.yaml"), "obj",
                             options={"stem": "f"})
    text = out["f.obj"].decode()
    assert text.count("\no object1\n") == 1 and "object1.0" not in text
    assert out["f.mtl"].decode().count("newmtl ") == 3


def test_merge_of_members_with_their_own_materials_keeps_them():
    doc, _ = glb_parts(compile_text(
        "objects:\n  - merge:\n      - sphere: {radius: 1}\n        material: Red\n"
        "      - sphere: {center: [1, 0, 0], radius: 1}\n        material: Blue\n", "glb"))
    assert sorted(m["name"] for m in doc["materials"]) == ["Blue", "Red"]
    (group,) = [n for n in doc["nodes"] if n["name"] == "object0"]   # both, in one group
    assert [doc["nodes"][k]["name"] for k in group["children"]] == ["object0.0", "object0.1"]


def test_the_users_name_is_on_the_node_a_user_selects():
    doc, _ = glb_parts(example_glb("fig18"))
    roots = [doc["nodes"][k]["name"] for k in doc["scenes"][0]["nodes"]]
    assert roots[:2] == ["stars", "pyramid"]
    (pyramid,) = [n for n in doc["nodes"] if n["name"] == "pyramid"]
    names = [doc["nodes"][k]["name"] for k in pyramid["children"]]
    assert names[:2] == ["pyramid[0]", "pyramid[1]"] and len(names) == 15625
    doc, _ = glb_parts(compile_text(
        "objects:\n  - union:\n      - sphere: {radius: 1}\n      - sphere: {radius: 1}\n"
        "        name: right\n        translate: [2, 0, 0]\n    name: pair\n", "glb"))
    (pair,) = [n for n in doc["nodes"] if n["name"] == "pair"]
    assert [doc["nodes"][k]["name"] for k in pair["children"]] == ["pair.0", "right"]


def test_intensity_rule_without_meshes_falls_back_to_the_colour():
    from gencompile import ir
    li = ir.Light(location=np.array([0.0, 1, 0]), color=ir.Color(np.array([0.5, 0.5, 0.5])))
    assert gltf.light_intensity(li, None) == 0.5


def test_many_instances_of_few_colours_are_one_instanced_node_per_colour():
    doc, blob = glb_parts(compile_text(
        "objects:\n  - repeat: {i: {from: 0, to: 9}}\n    sphere: {center: [i, 0, 0], "
        "radius: 0.3}\n    material: {pigment: \"if(i % 2, [1, 0, 0], [0, 0, 1])\"}\n", "glb",
        {"gpu_instancing_min": 3}))
    (parent,) = [n for n in doc["nodes"] if n["name"] == "object0"]
    blue, red = (doc["nodes"][k] for k in parent["children"])
    assert (blue["name"], red["name"]) == ("object0:0", "object0:1")
    for node, rgb, x in ((blue, [0, 0, 1], [0, 2, 4, 6, 8]), (red, [1, 0, 0], [1, 3, 5, 7, 9])):
        material = doc["materials"][doc["meshes"][node["mesh"]]["primitives"][0]["material"]]
        assert material["pbrMetallicRoughness"]["baseColorFactor"][:3] == rgb
        t = accessor(doc, blob, node["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]
                     ["TRANSLATION"])
        assert t[:, 0].tolist() == x
