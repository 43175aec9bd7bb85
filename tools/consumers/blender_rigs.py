# Builds the retargeting tests' characters in Blender and exports them with Blender's own
# glTF exporter (io_scene_gltf2), headless:
#   blender -b --factory-startup --python blender_rigs.py -- RIGS.json
# RIGS.json: {"smpl": {"names": [24], "parents": [24], "rest": [24 × [x,y,z]] (glTF frame,
# metres, standing on y = 0)}, "rigs": [{"out": FILE.glb, "kind": "joints" | "rigify",
#   "names": {SMPL joint: bone name} (kind "joints"; SMPL joints left out get no bone),
#   "size": s (uniform proportion), "legs": l (extra factor on the legs' bones),
#   "arm_down": degrees (A-pose: the arms turned down about the body's front axis),
#   "roll": radians (each bone's roll, varied per bone), "units": u (1: metres, 100: cm with
#   the armature object scaled by 1/u), "extras": [[bone, parent, [dx,dy,dz]]] (extra bones,
#   glTF-frame offset from the parent's head), "limbs": {bone name or "*": width or [width,
#   depth]} (optional: each bone's box stretched along the bone, for a body one can see;
#   tools/render_character.py uses it)}]}.
# Each bone gets a small box of its own vertices, weighted to it alone, so every bone is a
# skin joint. A rig of kind "rigify" is Rigify's human metarig (the add-on must be there),
# skinned the same way. Exits non-zero on any error.
import json
import math
import sys

import bmesh
import bpy
from mathutils import Matrix, Vector


def blender(p):  # glTF (x, y up, z front) → Blender (x, -y front, z up)
    return Vector((p[0], -p[2], p[1]))


def bone_box(arm, bone, size, limbs):
    """The box's matrix: a cube of edge `size` at the bone's middle, or with `limbs` a box
    along the bone (in its own axes: y along it), its length at least its width."""
    if limbs is None:
        return Matrix.Translation(arm.matrix_world @ ((bone.head_local + bone.tail_local) / 2))
    w = limbs.get(bone.name, limbs["*"])
    w, d = (w, w) if isinstance(w, (int, float)) else w
    shape = Matrix.Diagonal((w, max(bone.length, w, d), d, 1.0))
    return arm.matrix_world @ bone.matrix_local @ Matrix.Translation((0, bone.length / 2, 0)) @ shape


def skin_boxes(arm, size, limbs=None):
    mesh = bpy.data.meshes.new("body")
    obj = bpy.data.objects.new("body", mesh)
    bpy.context.scene.collection.objects.link(obj)
    bm = bmesh.new()
    groups = []
    for bone in arm.data.bones:
        first = len(bm.verts)
        bmesh.ops.create_cube(bm, size=1.0 if limbs else size, matrix=bone_box(arm, bone, size, limbs))
        groups.append((bone.name, list(range(first, len(bm.verts)))))
    bm.to_mesh(mesh)
    bm.free()
    for name, verts in groups:
        obj.vertex_groups.new(name=name).add(verts, 1.0, "REPLACE")
    obj.parent = arm
    obj.matrix_parent_inverse = arm.matrix_world.inverted()
    mod = obj.modifiers.new("skin", "ARMATURE")
    mod.object = arm


def joints_rig(spec, smpl):
    names, parents, rest = smpl["names"], smpl["parents"], [Vector(p) for p in smpl["rest"]]
    size, legs, units = spec.get("size", 1.0), spec.get("legs", 1.0), spec.get("units", 1.0)
    leg_joints = {"L_Hip", "R_Hip", "L_Knee", "R_Knee", "L_Ankle", "R_Ankle", "L_Foot", "R_Foot"}
    # Proportions: every bone scaled by `size`, the legs' by `legs` more, rebuilt root-down.
    pos = [None] * 24
    for j in range(24):
        p = parents[j]
        if p < 0:
            pos[j] = rest[j] * size
        else:
            f = size * (legs if names[j] in leg_joints and names[j] not in ("L_Hip", "R_Hip") else 1.0)
            pos[j] = pos[p] + (rest[j] - rest[p]) * f
    lift = min(pos[names.index("L_Foot")].y, pos[names.index("R_Foot")].y) - rest[names.index("L_Foot")].y * size
    for j in range(24):
        pos[j] = pos[j] - Vector((0, lift, 0))
    # A-pose: each arm turned down about the front axis (z) at its shoulder.
    down = math.radians(spec.get("arm_down", 0.0))
    for side, sign in (("L", 1), ("R", -1)):
        pivot = pos[names.index(side + "_Shoulder")]
        turn = Matrix.Rotation(-sign * down, 3, Vector((0, 0, 1)))
        for j in ("_Elbow", "_Wrist", "_Hand"):
            k = names.index(side + j)
            pos[k] = pivot + turn @ (pos[k] - pivot)

    bpy.ops.object.armature_add(enter_editmode=True)
    arm = bpy.context.object
    arm.name = spec.get("armature", "Armature")
    eb = arm.data.edit_bones
    for b in list(eb):
        eb.remove(b)
    bone_of = spec["names"]
    children = {j: [k for k in range(24) if parents[k] == j] for j in range(24)}
    made = {}
    for j in range(24):
        name = bone_of.get(names[j])
        if not name:
            continue
        b = eb.new(name)
        b.head = blender(pos[j]) * units
        # Tail: towards the joint that continues the chain (spine for the pelvis, neck for
        # Spine3), else along the parent's bone for a leaf.
        nxt = {"Pelvis": "Spine1", "Spine3": "Neck"}.get(names[j])
        kids = [names.index(nxt)] if nxt else children[j]
        if kids:
            b.tail = blender(pos[kids[0]]) * units
        else:
            d = (pos[j] - pos[parents[j]]).normalized() * 0.08 * size
            b.tail = blender(pos[j] + d) * units
        if (b.tail - b.head).length < 1e-4:
            b.tail = b.head + Vector((0, 0, 0.05 * units))
        b.roll = spec.get("roll", 0.0) * (1 + (j % 3))
        p = parents[j]
        while p >= 0 and not bone_of.get(names[p]):
            p = parents[p]
        if p >= 0:
            b.parent = eb[bone_of[names[p]]]
        made[names[j]] = b
    for name, parent, offset in spec.get("extras", []):
        b = eb.new(name)
        b.head = eb[parent].head + blender(offset) * units
        b.tail = b.head + blender(offset).normalized() * 0.05 * units
        b.parent = eb[parent]
    bpy.ops.object.mode_set(mode="OBJECT")
    arm.scale = (1 / units,) * 3
    bpy.context.view_layer.update()
    return arm


def rigify_rig(spec):
    import addon_utils
    try:
        addon_utils.enable("rigify", default_set=True)
    except Exception:
        pass  # Blender 3.4 registers the metarig operator and then fails on its preferences
    bpy.ops.object.armature_human_metarig_add()
    return bpy.context.object


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    with open(argv[0]) as f:
        job = json.load(f)
    for spec in job["rigs"]:
        bpy.ops.wm.read_factory_settings(use_empty=True)
        arm = rigify_rig(spec) if spec["kind"] == "rigify" else joints_rig(spec, job["smpl"])
        skin_boxes(arm, 0.03 * spec.get("size", 1.0), spec.get("limbs"))
        bpy.ops.export_scene.gltf(filepath=spec["out"], export_format="GLB", export_animations=False)
        print("made", spec["out"], len(arm.data.bones), "bones")


try:
    main()
except Exception as e:
    import traceback
    traceback.print_exc()
    sys.exit(3)
