# Makes the README's picture of a user's character dancing (docs/img/character_dance.png):
# the Mixamo-named test rig (tools/consumers/blender_rigs.py, with boxes along its bones so
# the body shows), the demo dance put on it by `dancenet generate --character`, and a strip
# of poses at beat times rendered by Blender's Workbench engine, tiled side by side.
# Run from the repository root, headless (Debian 12's Blender 3.4), after building dancenet:
#   blender -b --factory-startup --python tools/render_character.py -- \
#       [--dancenet build/dancenet] [--song data/demo.wav] [--out docs/img/character_dance.png]
#       [--poses 5] [--keep DIR]
# --keep DIR leaves the rig, the dancing character and the single renders in DIR.
# A documentation picture, not a test; exits non-zero on any error.
import argparse
import json
import os
import subprocess
import sys
import tempfile

import bpy
import numpy as np
from mathutils import Vector

TILE = (240, 400)  # pixels per pose
FOOT_BOX = 0.07    # the feet's box thickness: the rest pose stands on the box, not in it


def smpl_rest(skeleton_file):
    """SMPL's 24 joints at rest (glTF frame, metres), the soles' boxes resting on y = 0."""
    with open(skeleton_file) as f:
        s = json.load(f)
    pos = []
    for j, p in enumerate(s["parents"]):
        o = Vector(s["offsets"][j])
        pos.append(o if p < 0 else pos[p] + o)
    floor = min(p.y for p in pos) - FOOT_BOX / 2
    return {"names": s["joints"], "parents": s["parents"], "rest": [[p.x, p.y - floor, p.z] for p in pos]}


def mixamo_rig(out):
    """tests/retarget/consumer_test.cpp's Mixamo rig (names, proportions, extra bones), its
    boxes stretched along the bones into a blocky body."""
    smpl_names = ["Pelvis", "L_Hip", "R_Hip", "Spine1", "L_Knee", "R_Knee", "Spine2", "L_Ankle", "R_Ankle", "Spine3",
                  "L_Foot", "R_Foot", "Neck", "L_Collar", "R_Collar", "Head", "L_Shoulder", "R_Shoulder", "L_Elbow",
                  "R_Elbow", "L_Wrist", "R_Wrist", "L_Hand", "R_Hand"]
    bones = ["Hips", "LeftUpLeg", "RightUpLeg", "Spine", "LeftLeg", "RightLeg", "Spine1", "LeftFoot", "RightFoot", "Spine2",
             "LeftToeBase", "RightToeBase", "Neck", "LeftShoulder", "RightShoulder", "Head", "LeftArm", "RightArm",
             "LeftForeArm", "RightForeArm", "LeftHand", "RightHand", "LeftHandMiddle1", "RightHandMiddle1"]
    m = "mixamorig:"
    widths = {"*": 0.09, "Hips": [0.30, 0.18], "Spine": [0.28, 0.17], "Spine1": [0.32, 0.18], "Spine2": [0.36, 0.2],
              "Neck": 0.08, "Head": [0.19, 0.22], "HeadTop_End": 0.02, "LeftShoulder": 0.1, "RightShoulder": 0.1,
              "LeftUpLeg": 0.15, "RightUpLeg": 0.15, "LeftLeg": 0.11, "RightLeg": 0.11, "LeftArm": 0.09,
              "RightArm": 0.09, "LeftForeArm": 0.075, "RightForeArm": 0.075, "LeftFoot": [0.09, FOOT_BOX],
              "RightFoot": [0.09, FOOT_BOX], "LeftToeBase": [0.09, FOOT_BOX * 0.7],
              "RightToeBase": [0.09, FOOT_BOX * 0.7], "LeftHand": [0.08, 0.035], "RightHand": [0.08, 0.035],
              "LeftHandMiddle1": [0.07, 0.03], "RightHandMiddle1": [0.07, 0.03], "LeftHandIndex1": 0.02}
    return {"out": out, "kind": "joints", "names": {j: m + b for j, b in zip(smpl_names, bones)}, "size": 1.1,
            "legs": 1.08, "extras": [[m + "HeadTop_End", m + "Head", [0, 0.15, 0]],
                                     [m + "LeftHandIndex1", m + "LeftHand", [0.08, 0, 0.02]]],
            "limbs": {(k if k == "*" else m + k): v for k, v in widths.items()}}


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def beat_times(dancenet, song, count, length):
    """`count` beats spread over the dance (not its first or last second)."""
    out = subprocess.run([dancenet, "beats", song], check=True, capture_output=True, text=True).stdout
    beats = [float(t) for t in out.split() if 1.0 <= float(t) <= length - 1.0]
    if len(beats) < count:
        raise SystemExit(f"{song}: only {len(beats)} beats inside the dance, {count} poses asked")
    step = len(beats) / count
    return [beats[int((i + 0.5) * step)] for i in range(count)]


def scene_setup():
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y = TILE
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.compression = 100
    scene.display_settings.display_device = "sRGB"
    scene.view_settings.view_transform = "Standard"
    shading = scene.display.shading
    shading.light = "STUDIO"
    shading.studio_light = "paint.sl"  # lights the floor as well as the body
    shading.color_type = "OBJECT"
    shading.show_shadows = True
    shading.show_cavity = True
    scene.display.shadow_focus = 0.3
    scene.world = bpy.data.worlds.new("world")
    scene.world.color = (0.75, 0.8, 0.85)
    bpy.ops.mesh.primitive_plane_add(size=40, location=(0, 0, 0))
    bpy.context.object.color = (0.95, 0.94, 0.9, 1)
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.data.sensor_fit = "VERTICAL"
    cam.data.lens = 38
    scene.camera = cam
    return scene, cam


def frame_camera(cam, hips):
    """The camera 4.6 m in front of the hips, a little to the side and above, looking at a
    point 0.9 m above the floor under them: the same framing for every pose."""
    target = Vector((hips.x, hips.y, 0.9))
    cam.location = target + Vector((1.4, -4.4, 0.5))
    cam.rotation_euler = (target - cam.location).to_track_quat("-Z", "Y").to_euler()


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(prog="render_character.py")
    ap.add_argument("--dancenet", default="build/dancenet")
    ap.add_argument("--song", default="data/demo.wav")
    ap.add_argument("--out", default="docs/img/character_dance.png")
    ap.add_argument("--poses", type=int, default=5)
    ap.add_argument("--keep")
    a = ap.parse_args(argv)
    if a.keep:
        os.makedirs(a.keep, exist_ok=True)
        render(a, a.keep)
    else:
        with tempfile.TemporaryDirectory(prefix="render_character.") as work:
            render(a, work)


def render(a, work):
    """Makes the rig and the dancing character in `work`, renders the poses there and writes
    the strip to a.out."""
    here = os.path.dirname(os.path.abspath(__file__))

    rig, dancing = os.path.join(work, "mixamo.glb"), os.path.join(work, "dancing.glb")
    job = {"smpl": smpl_rest(os.path.join(here, "..", "data", "smpl_skeleton.json")), "rigs": [mixamo_rig(rig)]}
    with open(os.path.join(work, "rigs.json"), "w") as f:
        json.dump(job, f)
    run([bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "3", "--python",
         os.path.join(here, "consumers", "blender_rigs.py"), "--", os.path.join(work, "rigs.json")])
    run([a.dancenet, "generate", a.song, "--character", rig, "--out", dancing])

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene, cam = scene_setup()
    bpy.ops.import_scene.gltf(filepath=dancing, import_shading="SMOOTH")
    scene.render.engine = "BLENDER_WORKBENCH"  # the importer switches it to Eevee
    arm = next(o for o in scene.objects if o.type == "ARMATURE")
    for o in scene.objects:
        if o.type == "MESH" and o.parent == arm:
            o.color = (0.8, 0.3, 0.08, 1)
    action = arm.animation_data.action
    fps = scene.render.fps / scene.render.fps_base
    length = action.frame_range[1] / fps
    print("dance", action.name, f"{length:.1f} s")

    tiles = []
    for i, t in enumerate(beat_times(a.dancenet, a.song, a.poses, length)):
        frame = t * fps
        scene.frame_set(int(frame), subframe=frame - int(frame))
        hips = arm.matrix_world @ arm.pose.bones["mixamorig:Hips"].head
        frame_camera(cam, hips)
        scene.render.filepath = os.path.join(work, f"pose{i}.png")
        bpy.ops.render.render(write_still=True)
        img = bpy.data.images.load(scene.render.filepath)
        tiles.append(np.array(img.pixels[:], dtype=np.float32).reshape(TILE[1], TILE[0], 4))
        print(f"pose {i}: beat at {t:.2f} s")

    strip = np.concatenate(tiles, axis=1)
    strip[:, TILE[0]::TILE[0], :3] = 1.0  # a thin white line between poses
    out = bpy.data.images.new("strip", strip.shape[1], strip.shape[0])
    out.pixels = strip.ravel()
    part = os.path.abspath(a.out) + ".part"
    out.save_render(part, scene=scene)  # the scene's PNG settings
    os.replace(part, a.out)             # never a half-written picture
    print("wrote", a.out)


try:
    main()
except SystemExit as e:
    if e.code not in (0, None):
        print("render_character.py:", e.code, file=sys.stderr)
        sys.exit(3)
except Exception:
    import traceback
    traceback.print_exc()
    sys.exit(3)
