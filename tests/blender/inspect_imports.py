"""Run by Blender's Python (bpy from PyPI, its own venv): import each glb/obj given on
the command line into an empty scene and print one JSON line per file with what Blender
made of it and what its importer said; `--render OUT.png FILE` renders FILE's import
with Cycles at 160x120 instead."""
import json
import os
import sys
import tempfile
import time

import bpy


def captured(fn):
    """Run fn() with file descriptors 1 and 2 sent to a file; (result, text)."""
    with tempfile.TemporaryFile(mode="w+") as tmp:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = os.dup(1), os.dup(2)
        os.dup2(tmp.fileno(), 1)
        os.dup2(tmp.fileno(), 2)
        try:
            result = fn()
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
        tmp.seek(0)
        return result, tmp.read()


def load(path, lighting="SPEC"):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if path.endswith(".obj"):
        return captured(lambda: bpy.ops.wm.obj_import(filepath=path))
    return captured(lambda: bpy.ops.import_scene.gltf(
        filepath=path, export_import_convert_lighting_mode=lighting))


def summary(path):
    start = time.time()
    result, text = load(path)
    seconds = round(time.time() - start, 2)
    objs = bpy.context.scene.objects
    meshes = [o for o in objs if o.type == "MESH"]
    return {"file": path, "result": sorted(result), "seconds": seconds,
            "messages": [ln for ln in text.splitlines() if ln.strip()],
            "mesh_objects": len(meshes),
            "meshes": len({o.data.name for o in meshes}),
            "materials": len({s.material.name for o in meshes for s in o.material_slots
                              if s.material is not None}),
            "cameras": sum(o.type == "CAMERA" for o in objs),
            "lights": sum(o.type == "LIGHT" for o in objs),
            "names": sorted(o.name for o in objs if o.type in ("EMPTY", "MESH"))[:50],
            "light_watts": sorted(round(o.data.energy, 3) for o in objs if o.type == "LIGHT")}


def glb_ambient(path):
    """The scene's extras.ambient of a glb (POV-Ray's ambient light), else black."""
    with open(path, "rb") as f:
        data = f.read()
    doc = json.loads(data[20:20 + int.from_bytes(data[12:16], "little")])
    return tuple(doc["scenes"][0].get("extras", {}).get("ambient", (0.0, 0.0, 0.0)))


def render(path, out):
    # "Unitless": candela shown as web viewers show it (three.js, model-viewer: a
    # surface lit at 1 lux shows 1/pi of its albedo). Blender's default "Standard"
    # mode divides by 683 lm/W, for a camera whose exposure is set to match.
    load(path, "COMPAT")
    scene = bpy.context.scene
    scene.camera = next(o for o in scene.objects if o.type == "CAMERA")
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.render.resolution_x, scene.render.resolution_y = 160, 120
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True          # alpha 0 where no object is
    scene.view_settings.view_transform = "Standard"   # plain sRGB, as POV-Ray writes
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = out
    # The world: a uniform light of the file's extras.ambient, POV-Ray's ambient term
    # (as the three.js test's environment), which lights a matte surface as it does.
    world = bpy.data.worlds.new("ambient")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (*glb_ambient(path), 1.0)
    background.inputs["Strength"].default_value = 1.0
    scene.world = world
    captured(lambda: bpy.ops.render.render(write_still=True))
    print(json.dumps({"file": path, "png": out}))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[0] == "--render":
        render(args[2], args[1])
    else:
        for f in args:
            print(json.dumps(summary(f)), flush=True)
