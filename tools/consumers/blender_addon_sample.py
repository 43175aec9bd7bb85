# Installs tools/blender/dancenet_import.py the way a user does (Preferences > Add-ons >
# Install, then enable), imports a dance with it and reports what Blender made of it, for
# tests/export/blender_addon_test.cpp.
#
# Usage (Blender 3.4, headless; BLENDER_USER_SCRIPTS pointing at a scratch folder keeps the
# install out of the user's own add-ons):
#   blender -b --factory-startup --python blender_addon_sample.py -- JOBS.json OUT.json
# JOBS.json: {"addon": path, "bad": a file the add-on must refuse, "dances": [{"file", "times": [s]}]}.
# OUT.json: {"bad_result", "bad_error" (the operator's report), "dances": [one result per dance,
# each imported into an emptied scene]}, a result being
#   result               the operator's return value
#   bones                [{name, parent (index, -1 at the top)}] in the armature's order
#   keys                 per F-curve data path and index: {keys, interpolation: [...], handles: [...]}
#   rotation             per time, per bone: the F-curves evaluated at the time's frame
#                        (1 + t * fps), mapped back to the file's local rotation R b R^-1,
#                        (x, y, z, w), not normalised
#   location             per time: the pelvis position those F-curves give, in the file's frame
#   positions            per time, per bone: the world head of the evaluated pose, in our
#                        Y-up frame (Blender (X, Y, Z) -> (X, Z, -Y))
#   markers              [[name, frame]], sorted by frame
#   sounds               [[name, filepath, frame_start]] of the sound strips
import json
import math
import sys

import bpy
from mathutils import Quaternion, Vector


def ours(v):
    return [v[0], v[2], -v[1]]


def clear_scene():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    scene = bpy.context.scene
    scene.timeline_markers.clear()
    if scene.sequence_editor:
        scene.sequence_editor_clear()


def sample(path, times):
    clear_scene()
    out = {"result": sorted(bpy.ops.import_scene.dancenet(filepath=path))}
    scene = bpy.context.scene
    arm = bpy.data.objects["dancenet"]
    action = arm.animation_data.action
    fps = scene.render.fps / scene.render.fps_base
    bones = list(arm.pose.bones)
    index = {b.name: i for i, b in enumerate(bones)}
    out["bones"] = [{"name": b.name, "parent": index[b.parent.name] if b.parent else -1} for b in bones]
    out["keys"] = {f"{c.data_path}[{c.array_index}]": {
        "keys": len(c.keyframe_points),
        "interpolation": sorted({k.interpolation for k in c.keyframe_points}),
        "handles": sorted({k.handle_left_type for k in c.keyframe_points} | {k.handle_right_type for k in c.keyframe_points}),
    } for c in action.fcurves}

    def curve(path, i):
        return action.fcurves.find(path, index=i)

    out["rotation"], out["location"], out["positions"] = [], [], []
    root = bones[0]
    for t in times:
        f = 1 + t * fps
        per_bone = []
        for b in bones:
            path = f'pose.bones["{b.name}"].rotation_quaternion'
            w, x, y, z = (curve(path, i).evaluate(f) for i in range(4))
            rest = b.bone.matrix_local.to_quaternion()
            q = rest @ Quaternion((w, x, y, z)) @ rest.inverted()  # linear in (w, x, y, z): no normalising
            per_bone.append([q.x, q.y, q.z, q.w])
        out["rotation"].append(per_bone)
        loc = Vector([curve(f'pose.bones["{root.name}"].location', i).evaluate(f) for i in range(3)])
        out["location"].append(list(root.bone.head_local + root.bone.matrix_local.to_3x3() @ loc))
        whole = math.floor(f)
        scene.frame_set(whole, subframe=f - whole)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        a = arm.evaluated_get(depsgraph)
        out["positions"].append([ours(a.matrix_world @ b.head) for b in a.pose.bones])
    out["markers"] = sorted(([m.name, m.frame] for m in scene.timeline_markers), key=lambda m: (m[1], m[0]))
    seqs = scene.sequence_editor.sequences_all if scene.sequence_editor else []
    out["sounds"] = [[s.name, bpy.path.abspath(s.sound.filepath), s.frame_start] for s in seqs if s.type == "SOUND"]
    return out


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    with open(argv[0]) as f:
        jobs = json.load(f)
    bpy.ops.preferences.addon_install(filepath=jobs["addon"], overwrite=True)
    bpy.ops.preferences.addon_enable(module="dancenet_import")
    clear_scene()
    # An operator that reports an error raises it when Blender runs a script.
    try:
        out = {"bad_result": sorted(bpy.ops.import_scene.dancenet(filepath=jobs["bad"]))}
    except RuntimeError as e:
        out = {"bad_result": ["CANCELLED"], "bad_error": str(e)}
    out["dances"] = [sample(d["file"], [float(t) for t in d["times"]]) for d in jobs["dances"]]
    with open(argv[1], "w") as f:
        json.dump(out, f)


main()
