# dancenet dance importer for Blender (3.4+): File > Import > dancenet dance (.json).
#
# Reads our JSON motion (docs/design.md; `dancenet generate SONG --out dance.json`) and builds
# an editable scene: an armature of the file's skeleton, a simple box body skinned to it, the
# dance as an action, a timeline marker on every beat (named "bar N" or "phrase N" where a
# bar or an 8-count phrase starts, when the file lists "bars" and "phrases"), and the song as
# a sound strip so the scene plays with music.
#
# The action keeps the model's curves exactly when the file has them ("curves": per beat
# interval and pose parameter a 4-knot cubic Hermite curve): a keyframe at every knot (the
# key poses on the beats and the curves' inner knots), Bezier handles at p -/+ m*dt/3 (dt the
# neighbouring segment's length, m the slope per second) with free handle types, which is the
# cubic Hermite <-> Bezier identity, so Blender's F-curves are the Hermite curves. Rotations
# are quaternion F-curves. Without curves, every frame becomes a linear keyframe.
#
# Frames: the armature object turns our Y-up frame into Blender's Z-up one (a 90 degree turn
# about X), so armature space is the file's space. Each bone points at its child; its pose
# rotation is the file's local rotation seen in the bone's rest orientation R, b = R^-1 q R,
# a fixed linear map of the quaternion's four components, and the pelvis location is
# R^-1 (p - rest head). Linear maps carry Hermite curves to Hermite curves, so the F-curves
# are still exact. Time t (s) is frame 1 + t * fps.
#
# Install: Edit > Preferences > Add-ons > Install..., pick this file, tick "Import-Export:
# dancenet dance". Headless: blender -b --python-expr "import bpy;
# bpy.ops.preferences.addon_install(filepath='dancenet_import.py');
# bpy.ops.preferences.addon_enable(module='dancenet_import')".
import bisect
import json
import math
import os

import bpy
from bpy.props import BoolProperty, StringProperty
from bpy_extras.io_utils import ImportHelper
from mathutils import Matrix, Quaternion, Vector

bl_info = {
    "name": "dancenet dance",
    "author": "dancenet",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > dancenet dance (.json)",
    "description": "Import a dancenet dance: armature, body, editable curves, beat markers, song",
    "category": "Import-Export",
}


class DanceError(Exception):
    """A problem with the file, reported as one line."""


# ---- Hermite tracks ---------------------------------------------------------------------

class Track:
    """One scalar channel: knot times (s), values, and the slopes (per s) arriving at and
    leaving each knot; between knots the cubic Hermite of the two ends."""

    def __init__(self):
        self.times, self.values, self.ins, self.outs = [], [], [], []

    def append_interval(self, t0, t1, u, p, s):
        # One interval's 4-knot curve: knots at u (normalised), slopes per unit of u.
        d = t1 - t0
        for k in range(4):
            t = t0 + u[k] * d
            if k == 0 and self.times and abs(self.times[-1] - t) < 1e-9:
                self.outs[-1] = s[0] / d  # the shared key pose: the previous interval's in-slope stays
                continue
            self.times.append(t)
            self.values.append(p[k])
            self.ins.append(s[k] / d)
            self.outs.append(s[k] / d)

    def value_slope(self, t, side):
        """Value at t and the slope just after (side > 0) or before (side < 0) t."""
        n = len(self.times)
        if n == 1 or t < self.times[0] or t > self.times[-1]:
            return (self.values[0] if t < self.times[0] else self.values[-1]), 0.0
        i = bisect.bisect_left(self.times, t)
        if self.times[i] == t:
            return self.values[i], (self.outs[i] if side > 0 else self.ins[i])
        i -= 1
        t0, t1 = self.times[i], self.times[i + 1]
        h = t1 - t0
        s = (t - t0) / h
        v0, v1, m0, m1 = self.values[i], self.values[i + 1], self.outs[i], self.ins[i + 1]
        value = ((2 * s**3 - 3 * s**2 + 1) * v0 + h * (s**3 - 2 * s**2 + s) * m0 + (-2 * s**3 + 3 * s**2) * v1
                 + h * (s**3 - s**2) * m1)
        slope = ((6 * s**2 - 6 * s) * v0 / h + (3 * s**2 - 4 * s + 1) * m0 + (-6 * s**2 + 6 * s) * v1 / h
                 + (3 * s**2 - 2 * s) * m1)
        return value, slope


def keys_of(tracks, matrix, offset):
    """Keys (time, values, in-slopes, out-slopes) of the channels matrix @ tracks + offset at
    the union of the tracks' knots: every segment is then one cubic of each track, so the
    linear combinations are cubics with those end values and slopes (an exact split)."""
    times = sorted({t for tr in tracks for t in tr.times})
    keys = []
    for t in times:
        v = [tr.value_slope(t, -1) for tr in tracks]
        w = [tr.value_slope(t, +1) for tr in tracks]
        value = matrix @ Vector([x[0] for x in v]) + offset
        keys.append((t, value, matrix @ Vector([x[1] for x in v]), matrix @ Vector([x[1] for x in w])))
    return keys


def conjugation_matrix(r):
    """The 4x4 map of a quaternion's (x, y, z, w) to the (w, x, y, z) of r^-1 q r."""
    rows = []
    for c in range(4):
        e = [0.0] * 4
        e[c] = 1.0
        q = Quaternion((e[3], e[0], e[1], e[2]))
        b = r.inverted() @ q @ r
        rows.append([b.w, b.x, b.y, b.z])
    return Matrix([[rows[c][k] for c in range(4)] for k in range(4)])


# ---- reading ----------------------------------------------------------------------------

def read_dance(path):
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        raise DanceError(f"cannot read '{path}': {e}")
    for field in ("bone_name", "parents", "offsets", "fps", "root_positions", "local_rotations"):
        if field not in d:
            raise DanceError(f"'{path}' is no dancenet motion: no '{field}'")
    names, parents, fps = d["bone_name"], d["parents"], d["fps"]
    J, T = len(names), len(d["root_positions"])
    if J == 0 or len(parents) != J or len(d["offsets"]) != J or not (fps > 0) or T == 0 or len(d["local_rotations"]) != T:
        raise DanceError(f"'{path}': inconsistent skeleton or frame counts")
    for j, p in enumerate(parents):
        if not (p < j and (p >= 0 or j == 0)):
            raise DanceError(f"'{path}': joint {j} has parent {p}; parents must come first")
    if "curves" in d:
        for iv in d["curves"]["intervals"]:
            for field in ("p1", "u2", "p2", "u3", "p3", "p4", "s1", "s2", "s3", "s4"):
                if len(iv[field]) != 7 * J:
                    raise DanceError(f"'{path}': curve field '{field}' has {len(iv[field])} numbers, want {7 * J}")
    return d


def tracks_of(d):
    """Per pose parameter, the Hermite track of the file's curves."""
    C = 7 * len(d["bone_name"])
    tracks = [Track() for _ in range(C)]
    for iv in d["curves"]["intervals"]:
        t0, t1 = iv["begin_s"], iv["end_s"]
        for c in range(C):
            tracks[c].append_interval(t0, t1, (0.0, iv["u2"][c], iv["u3"][c], 1.0),
                                      (iv["p1"][c], iv["p2"][c], iv["p3"][c], iv["p4"][c]),
                                      (iv["s1"][c], iv["s2"][c], iv["s3"][c], iv["s4"][c]))
    return tracks


def frame_tracks(d):
    """Without curves: piecewise-linear tracks through the frames (slopes of each segment)."""
    fps, T, J = d["fps"], len(d["root_positions"]), len(d["bone_name"])
    tracks = [Track() for _ in range(7 * J)]
    prev = [None] * J
    for t in range(T):
        for j in range(J):
            q = d["local_rotations"][t][j]
            if prev[j] is not None and sum(a * b for a, b in zip(q, prev[j])) < 0:
                q = [-x for x in q]  # the short way between frames
            prev[j] = q
            for c in range(4):
                tracks[7 * j + 3 + c].times.append(t / fps)
                tracks[7 * j + 3 + c].values.append(q[c])
        for c in range(3):
            tracks[c].times.append(t / fps)
            tracks[c].values.append(d["root_positions"][t][c])
    for tr in tracks:
        n = len(tr.times)
        slopes = [(tr.values[i + 1] - tr.values[i]) * fps for i in range(n - 1)] if n > 1 else []
        tr.ins = [0.0] + slopes
        tr.outs = slopes + [0.0]
    return tracks


# ---- building ---------------------------------------------------------------------------

def rest_heads(d):
    """Joint positions in the rest pose (file space), the feet on the floor."""
    heads = []
    for j, p in enumerate(d["parents"]):
        o = Vector(d["offsets"][j])
        heads.append(o if p < 0 else heads[p] + o)
    lift = -min(h.y for h in heads)
    return [h + Vector((0, lift, 0)) for h in heads]


def build_armature(context, d, heads):
    names, parents = d["bone_name"], d["parents"]
    data = bpy.data.armatures.new("dancenet")
    arm = bpy.data.objects.new("dancenet", data)
    context.collection.objects.link(arm)
    arm.rotation_euler = (math.pi / 2, 0, 0)  # file Y up -> Blender Z up: (x, y, z) -> (x, -z, y)
    context.view_layer.objects.active = arm
    bpy.ops.object.mode_set(mode="EDIT")
    children = [[k for k, p in enumerate(parents) if p == j] for j in range(len(names))]
    bones = []
    for j, name in enumerate(names):
        b = data.edit_bones.new(name)
        b.head = heads[j]
        if children[j]:
            target = sum((heads[k] for k in children[j]), Vector()) / len(children[j])
        else:  # a leaf continues its parent's direction
            p = parents[j]
            direction = (heads[j] - heads[p]) if p >= 0 else Vector((0, 1, 0))
            target = heads[j] + direction.normalized() * max(0.05, 0.5 * direction.length)
        if (target - heads[j]).length < 1e-4:
            target = heads[j] + Vector((0, 0.05, 0))
        b.tail = target
        b.roll = 0
        if parents[j] >= 0:
            b.parent = bones[parents[j]]
        bones.append(b)
    bpy.ops.object.mode_set(mode="OBJECT")
    return arm


def build_body(context, arm, d, heads):
    """A box around every bone, rigidly skinned to it."""
    verts, faces, groups = [], [], []
    box = [(0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)]
    for j, bone in enumerate(arm.data.bones):
        head, tail = bone.head_local, bone.tail_local
        axis = tail - head
        width = min(0.07, max(0.02, 0.2 * axis.length))
        side = axis.orthogonal().normalized() * width
        other = axis.cross(side).normalized() * width
        base = len(verts)
        for end in (head, tail):
            for a, b in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
                verts.append(end + a * side + b * other)
        faces += [tuple(base + i for i in f) for f in box]
        groups.append((bone.name, list(range(base, base + 8))))
    mesh = bpy.data.meshes.new("body")
    mesh.from_pydata([tuple(v) for v in verts], [], faces)
    body = bpy.data.objects.new("body", mesh)
    context.collection.objects.link(body)
    body.parent = arm
    for name, members in groups:
        body.vertex_groups.new(name=name).add(members, 1.0, "REPLACE")
    body.modifiers.new("armature", "ARMATURE").object = arm
    return body


def add_keys(action, path, group, keys, fps, frame_of, interpolation):
    """One F-curve per component of `keys` (time, values, in-slopes, out-slopes): keyframes
    with free Bezier handles at value -/+ slope * dt / 3, dt the segment on that side."""
    for c in range(len(keys[0][1])):
        fc = action.fcurves.new(path, index=c, action_group=group)
        fc.keyframe_points.add(len(keys))
        for i, (t, v, vin, vout) in enumerate(keys):
            k = fc.keyframe_points[i]
            k.co = (frame_of(t), v[c])
            k.interpolation = interpolation
            k.handle_left_type = k.handle_right_type = "FREE"
            left = (t - keys[i - 1][0]) / 3 if i > 0 else 0.0
            right = (keys[i + 1][0] - t) / 3 if i + 1 < len(keys) else 0.0
            k.handle_left = (frame_of(t) - left * fps, v[c] - vin[c] * left)
            k.handle_right = (frame_of(t) + right * fps, v[c] + vout[c] * right)


def load(context, path, song="", body=True):
    d = read_dance(path)
    scene = context.scene
    fps = float(d["fps"])
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps

    def frame_of(t):
        return 1 + t * fps

    heads = rest_heads(d)
    if context.object and context.object.mode != "OBJECT":
        bpy.ops.object.mode_set(mode="OBJECT")
    arm = build_armature(context, d, heads)
    if body:
        build_body(context, arm, d, heads)

    curves = "curves" in d
    tracks = tracks_of(d) if curves else frame_tracks(d)
    interpolation = "BEZIER" if curves else "LINEAR"
    action = bpy.data.actions.new("dance")
    arm.animation_data_create().action = action
    for j, name in enumerate(d["bone_name"]):
        pb = arm.pose.bones[name]
        pb.rotation_mode = "QUATERNION"
        rest = arm.data.bones[name].matrix_local.to_quaternion()
        keys = keys_of(tracks[7 * j + 3:7 * j + 7], conjugation_matrix(rest), Vector((0, 0, 0, 0)))
        add_keys(action, f'pose.bones["{name}"].rotation_quaternion', name, keys, fps, frame_of, interpolation)
        if j == 0:
            inverse = rest.inverted().to_matrix()
            keys = keys_of(tracks[0:3], inverse, -(inverse @ heads[0]))
            add_keys(action, f'pose.bones["{name}"].location', name, keys, fps, frame_of, interpolation)
    end = max(tr.times[-1] for tr in tracks if tr.times)  # (frames only fill the channels used)
    scene.frame_start = 1
    scene.frame_end = max(2, math.ceil(frame_of(end)))

    # One marker per beat, named by the largest unit starting there: a phrase, else a bar, else
    # the beat itself (markers on one frame would print their names over each other).
    marks = {}
    for unit in ("beat", "bar", "phrase"):
        for i, b in enumerate(d.get(unit + "s", [])):
            marks[round(frame_of(b))] = f"{unit} {i + 1}"
    for frame, name in sorted(marks.items()):
        scene.timeline_markers.new(name, frame=frame)

    song = song or d.get("song", "")
    if song and not os.path.isabs(song):
        song = os.path.join(os.path.dirname(os.path.abspath(path)), song)
    warnings = []
    if song and not os.path.isfile(song):  # the dance is still worth having without its music
        warnings.append(f"song '{song}' not found; pick it in the importer's Song field")
    elif song:
        scene.sequence_editor_create()
        scene.sequence_editor.sequences.new_sound(os.path.basename(song), song, 1, 1)
    return warnings


class ImportDancenetDance(bpy.types.Operator, ImportHelper):
    """Import a dancenet dance (.json): armature, body, curves, beat markers, song"""
    bl_idname = "import_scene.dancenet"
    bl_label = "Import dancenet dance"
    bl_options = {"REGISTER", "UNDO"}

    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})
    song: StringProperty(name="Song", description="The song (default: the file's own 'song', beside it)",
                         subtype="FILE_PATH", default="")
    body: BoolProperty(name="Body", description="Add a simple box body skinned to the armature", default=True)

    def execute(self, context):
        try:
            for warning in load(context, self.filepath, self.song, self.body):
                self.report({"WARNING"}, warning)
        except DanceError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        except (KeyError, TypeError, ValueError, IndexError, ZeroDivisionError) as e:  # wrong shapes or types inside
            self.report({"ERROR"}, f"'{self.filepath}' is a malformed dancenet motion ({type(e).__name__}: {e})")
            return {"CANCELLED"}
        return {"FINISHED"}


def menu_import(self, context):
    self.layout.operator(ImportDancenetDance.bl_idname, text="dancenet dance (.json)")


def register():
    bpy.utils.register_class(ImportDancenetDance)
    bpy.types.TOPBAR_MT_file_import.append(menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(menu_import)
    bpy.utils.unregister_class(ImportDancenetDance)


if __name__ == "__main__":
    register()
