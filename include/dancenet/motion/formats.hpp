// Motion file formats, read and write. Every reader returns a Motion in our frame
// (right-handed, +Y up, metres, unit local quaternions) and throws std::runtime_error with
// one line naming the file and the problem for missing, truncated, corrupt or inconsistent
// input (wrong lengths, NaN, non-unit quaternions, unknown joints, absurd sizes). Writers
// write to a temporary file and rename it, so a failed write leaves nothing half-written.
// Details and conventions: docs/motion.md.
#pragma once

#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>
#include <vector>

namespace dancenet::motion {

// PhantomDance motion JSON: {"bone_name": [N], "root_positions": T×3, "rotations": T×N×4}
// with WORLD rotations (xyzw), 30 fps, in Unity's frame (left-handed: x right, y up,
// z forward). Conversion to ours mirrors x (UnityGLTF's convention): positions
// (x,y,z) → (−x,y,z), quaternions (x,y,z,w) → (x,−y,−z,w); a joint on the character's left
// stays on its left (+x in SMPL). Bones are matched to the SMPL skeleton by name (exact,
// or ignoring case, '_' and a "m_avg_" prefix); an unknown bone or a missing SMPL joint is
// an error. Quaternions whose norm is off 1 by more than 0.05 are an error; smaller
// deviations are renormalised.
Motion read_phantomdance(const std::string& path);
// The inverse: SMPL-named bones, world rotations, Unity frame. Needs a motion on a skeleton
// with SMPL joint names (any order); fps is not stored (PhantomDance is 30 fps).
void write_phantomdance(const std::string& path, const Motion& motion);

// Our JSON motion (docs/design.md): PhantomDance's fields in OUR frame (`bone_name`,
// `root_positions` T×3, `rotations` T×J×4 world xyzw) plus `fps`, `beats` (s), `parents`,
// `offsets` (J×3 m), `local_rotations` (T×J×4) and `joint_positions` (T×J×3 world).
// The reader needs `fps` (that is how it tells ours from PhantomDance) and takes the
// skeleton from bone_name/parents/offsets (or SMPL, by name, when those are absent) and
// rotations from local_rotations (or from the world rotations when absent).
// Optional fields, written when given and ignored by the reader (older files lack them):
// `song` (the song's file name); `bars` and `phrases`, the song's downbeats and 8-count phrase
// starts in seconds (MusicBars; the Blender add-on puts markers on them); and `curves`, the
// Hermite curves the frames were sampled
// from (hermite.hpp's CurveFit, as curves_to_motion samples them), so that tools can
// rebuild editable curves (tools/blender/dancenet_import.py does):
//   "curves": {"layout": "pose vector: 7 per joint, position x y z then rotation x y z w",
//              "intervals": [{"begin_s", "end_s", "p1", "u2", "p2", "u3", "p3", "p4",
//                             "s1", "s2", "s3", "s4"}, ...]}
// with each interval's times in seconds from the motion's first frame and every field but
// the times a list of one number per pose parameter (7·J), in hermite.hpp's terms (u in
// [0, 1], slopes per unit of u).
Motion read_motion_json(const std::string& path);
// The song's bars at a motion's beats (audio::BarTrack's downbeats and phrase_starts).
struct MusicBars {
  std::vector<double> downbeats, phrase_starts;  // seconds; both empty: none known
};
void write_motion_json(const std::string& path, const Motion& motion, const CurveFit* curves = nullptr,
                       const std::string& song = "", const MusicBars& bars = {});

// Reads by extension and content: .bvh → read_bvh, .pkl → read_aistpp, .json → ours when
// it has "fps", else PhantomDance.
Motion read_motion(const std::string& path);

// Checks a Motion's invariants (skeleton valid, T×J rotations, finite values, unit
// quaternions within `tolerance`, positive fps); `what` names the source in the error.
void validate_motion(const Motion& motion, const std::string& what, float tolerance = 1e-3f);


// BVH of any skeleton: channels in any order per joint, rotations composed in the listed
// order (CHANNELS … Zrotation Xrotation Yrotation → R = Rz·Rx·Ry), units cm → m, Y up,
// right-handed (as ours). Position channels either REPLACE the joint's OFFSET or ADD to it;
// files differ, and the reader decides per file (docs/motion.md): it compares, over all
// joints with position channels, the channels' frame-0 values with the OFFSETs; when they
// are closer to the OFFSETs than to zero the channels replace, else they add. A root whose
// only child also carries position channels (a static "joint_Root" above "Hips") is folded
// into that child, which becomes joint 0. Other non-root translation channels become a
// constant offset (their mean). End Sites are not joints.
Motion read_bvh(const std::string& path);
// Writes the motion's own skeleton: root with 6 channels (Xposition Yposition Zposition
// Zrotation Yrotation Xrotation, root OFFSET 0 so both position conventions read it the
// same), other joints 3 rotation channels (Z Y X), metres → cm, an End Site on each leaf.
void write_bvh(const std::string& path, const Motion& motion);

// For each of the 24 SMPL joints, the index of the joint of `skeleton` that plays its part
// (by name: Poser/DAZ "lShldr", Reallusion "CC_Base_L_Upperarm", Mixamo "LeftArm" (and Ready
// Player Me, which uses Mixamo's names), Bandai "UpperArm_L", Unreal "upperarm_l", Rigify
// "DEF-upper_arm.L" / metarig "spine.003", VRoid "J_Bip_L_UpperArm", Blender ".L"/"_L",
// SMPL's own names, ...), or -1 where the names do not tell.
std::vector<int> smpl_joint_map(const Skeleton& skeleton);


// An AIST++ motion (.pkl: a pickled dict with `smpl_poses` T×72 or T×24×3 axis-angle
// radians, `smpl_trans` T×3, `smpl_scaling` (1,) or a number, optional `smpl_loss`), read
// by a native pickle reader (protocols 2–5, numpy arrays of float/int; no Python code is
// ever run). SMPL skeleton, 60 fps, root position = smpl_trans / smpl_scaling (metres).
Motion read_aistpp(const std::string& path);

// The music file of an AIST++ sequence: the fifth '_'-separated field of its name plus
// ".wav" ("gBR_sBM_cAll_d04_mBR0_ch01" or ".../gBR_sBM_cAll_d04_mBR0_ch01.pkl" → "mBR0.wav").
// Throws when the name has fewer than five fields or the field does not start with 'm'.
std::string aistpp_music_name(const std::string& sequence);

}  // namespace dancenet::motion
