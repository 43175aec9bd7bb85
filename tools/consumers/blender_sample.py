# Loads our files with Blender's own importers (glTF 2.0: io_scene_gltf2; BVH: io_anim_bvh;
# FBX: io_scene_fbx; all bundled with Blender) and samples the animation the way Blender plays it: scene frame
# set, depsgraph evaluated, bones posed, armature modifier applied to the skinned mesh.
#
# Usage (Blender 3.4, headless):
#   blender -b --factory-startup --python blender_sample.py -- IN OUT.json [--skin-stride N] T1 T2 ...
#   blender -b --factory-startup --python blender_sample.py -- JOBS.json OUT.json
# JOBS.json batches several files in one Blender start: [{"file", "times": [s...],
# "skin_stride": N}, ...]; OUT.json is then a list of results in the same order (one file:
# one result). Between files the scene is reset to factory settings.
#
# A result (JSON):
#   blender, importer   versions
#   rate                scene frames per second (fps / fps_base) while sampling
#   bones               [{name, parent (index into bones, -1 at the top), rest: [x,y,z] world
#                       head position before any animation}], the armature's bones in
#                       Blender's order. Names are the glTF node / FBX model / BVH joint
#                       names, which are ours.
#   keys                [first, last] key time of the imported action, s
#   interpolation       the keyframes' interpolation modes in Blender (sorted)
#   times               the requested times, s
#   positions           per time, per bone, world head position [x,y,z]
#   skin                (glTF, FBX, --skin-stride N > 0) per skinned mesh, every N-th vertex:
#                       {mesh, vertices (count), bind: [[x,y,z]] world position of the rest
#                       mesh, joint: [name of the vertex group with the largest weight],
#                       positions: per time [[x,y,z]] world position after the armature
#                       modifier}
# All positions are in our frame, not Blender's: right-handed, Y up, metres. Blender is Z up;
# both importers map a Y-up file point (x, y, z) to Blender (x, -z, y) (glTF: always; BVH:
# its defaults axis_forward='-Z', axis_up='Y', passed here explicitly), so a Blender point
# (X, Y, Z) is reported as (X, Z, -Y). BVH files are in cm: imported with global_scale 0.01.
#
# Time → frame: the glTF importer keys glTF time t at frame t · scene.render.fps (it ignores
# fps_base; factory settings: 24 fps, fps_base 1), so time t is sampled at that frame. The BVH
# importer, with update_scene_fps, sets the scene to the file's frame rate and keys BVH frame
# k at frame_start + k (frame_start 1); time t is sampled at frame 1 + t · fps / fps_base.
# The FBX importer sets the scene's rate from the file (TimeMode) and keys FBX time t at frame
# 1 + t · scene.render.fps (its default anim_offset 1); time t is sampled there. FBX is imported
# with the importer's defaults: the file's own axes (Y up) and units (cm, so a scale of 0.01).
# Fractional frames are evaluated as subframes.
#
# Exit status 0, or 2 with a one-line message on stderr when a file cannot be loaded.
import json
import math
import sys

import addon_utils
import bpy


def fail(message):
    sys.stderr.write(f"blender_sample: {message}\n")
    sys.stdout.flush()
    sys.exit(2)


def ours(v):
    # Blender Z-up (X, Y, Z) → our Y-up (X, Z, −Y); the inverse of the importers' (x, −z, y).
    return [v[0], v[2], -v[1]]


def addon_version(module):
    for mod in addon_utils.modules():
        if mod.__name__ == module:
            return module + " " + ".".join(str(n) for n in mod.bl_info["version"])
    return module


def import_file(path):
    """Imports `path`; returns (armature object, importer, frame of time t)."""
    scene = bpy.context.scene
    lower = path.lower()
    if lower.endswith((".glb", ".gltf")):
        # Debian 12's Blender 3.4.1 ships numpy 1.24, which removed np.bool; the importer's
        # default shading option ("NORMALS") still uses it and fails on every mesh
        # (glTF-Blender-IO issue 1844, fixed in Blender 3.5). "SMOOTH" avoids that code and
        # suits our body, whose normals are smooth; the importer keeps the file's normals.
        result = bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
        importer = addon_version("io_scene_gltf2")
        fps = scene.render.fps

        def frame(t):
            return t * fps
    elif lower.endswith(".bvh"):
        # The BVH importer opens the file with mode "rU"; Debian 12 runs Blender 3.4.1 on
        # Python 3.11, which removed "U" (universal newlines, the default of text mode
        # since Python 3.0), so every BVH import fails there. The importer's module gets an
        # `open` that drops the "U"; reading is otherwise unchanged.
        from io_anim_bvh import import_bvh
        import_bvh.open = lambda file, mode="r", *args, **kw: open(file, mode.replace("U", ""), *args, **kw)
        result = bpy.ops.import_anim.bvh(filepath=path, axis_forward="-Z", axis_up="Y", global_scale=0.01,
                                         frame_start=1, update_scene_fps=True, use_fps_scale=False,
                                         rotate_mode="NATIVE")
        importer = addon_version("io_anim_bvh")
        rate = scene.render.fps / scene.render.fps_base

        def frame(t):
            return 1 + t * rate
    elif lower.endswith(".fbx"):
        result = bpy.ops.import_scene.fbx(filepath=path)
        importer = addon_version("io_scene_fbx")
        fps = scene.render.fps

        def frame(t):
            return 1 + t * fps
    else:
        raise RuntimeError("not a .glb, .gltf, .fbx or .bvh file")
    if result != {"FINISHED"}:
        raise RuntimeError(f"importer returned {result}")
    armatures = [o for o in scene.objects if o.type == "ARMATURE"]
    if len(armatures) != 1:
        raise RuntimeError(f"{len(armatures)} armatures, expected 1")
    arm = armatures[0]
    if not arm.animation_data or not arm.animation_data.action:
        raise RuntimeError("the armature has no action")
    return arm, importer, frame


def key_range(action, frame):
    # Key time = the time whose frame is the key's frame (frame() is affine in t).
    f0, f1 = frame(0.0), frame(1.0)
    lo, hi = action.frame_range
    return [(lo - f0) / (f1 - f0), (hi - f0) / (f1 - f0)]


def sample(job):
    path = job["file"]
    times = [float(t) for t in job["times"]]
    stride = int(job.get("skin_stride", 0))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    try:
        arm, importer, frame = import_file(path)
    except Exception as e:  # the importers raise RuntimeError and others on bad files
        fail(f"cannot load '{path}': {e}")
    scene = bpy.context.scene
    action = arm.animation_data.action
    bones = list(arm.pose.bones)
    index = {b.name: i for i, b in enumerate(bones)}
    meshes = [o for o in scene.objects
              if o.type == "MESH" and any(m.type == "ARMATURE" and m.object == arm for m in o.modifiers)]

    # Rest: the armature's edit (rest) bones and the undeformed meshes.
    out = {
        "file": path,
        "blender": bpy.app.version_string,
        "importer": importer,
        "rate": scene.render.fps / scene.render.fps_base,
        "bones": [{"name": b.name, "parent": index[b.parent.name] if b.parent else -1,
                   "rest": ours(arm.matrix_world @ b.bone.head_local)} for b in bones],
        "keys": key_range(action, frame),
        "interpolation": sorted({k.interpolation for c in action.fcurves for k in c.keyframe_points}),
        "times": times,
        "positions": [],
    }
    skin = []
    if stride > 0:
        for o in meshes:
            picked = list(range(0, len(o.data.vertices), stride))
            groups = {g.index: g.name for g in o.vertex_groups}
            joint = []
            for i in picked:
                weights = o.data.vertices[i].groups
                joint.append(groups[max(weights, key=lambda g: g.weight).group] if len(weights) else "")
            skin.append({"object": o, "picked": picked, "mesh": o.name, "vertices": len(o.data.vertices),
                         "bind": [ours(o.matrix_world @ o.data.vertices[i].co) for i in picked],
                         "joint": joint, "positions": []})

    for t in times:
        f = frame(t)
        whole = math.floor(f)
        scene.frame_set(whole, subframe=f - whole)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        arm_eval = arm.evaluated_get(depsgraph)
        out["positions"].append([ours(arm_eval.matrix_world @ b.head) for b in arm_eval.pose.bones])
        for s in skin:
            o = s["object"].evaluated_get(depsgraph)
            mesh = o.to_mesh()
            s["positions"].append([ours(o.matrix_world @ mesh.vertices[i].co) for i in s["picked"]])
            o.to_mesh_clear()
    if stride > 0:
        out["skin"] = [{k: v for k, v in s.items() if k not in ("object", "picked")} for s in skin]
    return out


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) < 2:
        fail("usage: blender -b --factory-startup --python blender_sample.py -- "
             "(IN OUT.json [--skin-stride N] T1 T2 ... | JOBS.json OUT.json)")
    first, out_path, rest = argv[0], argv[1], argv[2:]
    batch = first.lower().endswith(".json")
    if batch:
        try:
            with open(first) as f:
                jobs = json.load(f)
        except (OSError, ValueError) as e:
            fail(f"cannot read jobs '{first}': {e}")
    else:
        stride = 0
        if "--skin-stride" in rest:
            at = rest.index("--skin-stride")
            stride = int(rest[at + 1])
            del rest[at:at + 2]
        try:
            times = [float(t) for t in rest]
        except ValueError:
            fail(f"times must be numbers: {' '.join(rest)}")
        jobs = [{"file": first, "times": times, "skin_stride": stride}]
    results = [sample(job) for job in jobs]
    with open(out_path, "w") as f:
        json.dump(results if batch else results[0], f)


main()
