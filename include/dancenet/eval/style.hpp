// Nearest-style check: which style's key-pose vocabulary a dance's key poses come from.
//
// Issue 6's test of whether a model dances a song's style: the dataset's vocabulary lists
// each style's poses (the synthetic set writes it as vocabulary.json); a dance's key poses
// (its pose at every music beat) are matched to the nearest pose of each style, and the
// style with the smallest mean distance is the dance's. Distance between two poses: the
// mean over the 24 SMPL joints of the geodesic angle between their local rotations, in
// degrees (2·acos|q₁·q₂|), so it ignores root position and the sign of quaternions.
// Key poses in the synthetic set are blends between the style's stance and a move, and
// distinct stances (partner hold, salsa arms, ...) are what separate the styles.
#pragma once

#include "dancenet/eval/sequence.hpp"

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace dancenet::eval {

using JointRotations = std::vector<Eigen::Quaterniond>;  // 24 local rotations, SMPL order

struct StyleVocabulary {
  std::map<std::string, std::vector<JointRotations>> styles;  // style name → its poses
};

// Reads {"styles": {NAME: {"moves": [{"local_rotations": [[x,y,z,w] × 24], ...}, ...]}}}.
// Throws std::runtime_error naming the file and the problem (missing, not JSON, a style
// without moves, a pose without 24 unit quaternions).
StyleVocabulary read_style_vocabulary(const std::string& path);

// Mean joint geodesic angle between two poses, degrees.
double pose_distance_deg(const JointRotations& a, const JointRotations& b);

// The dance's key poses: its local rotations at the frames nearest its beats (beats outside
// the dance are skipped). Needs `parameters` (pose vectors) of the 24 SMPL joints.
std::vector<JointRotations> key_poses_at_beats(const Sequence& dance);

// Mean over `key_poses` of the distance to the nearest pose of each style; the style with
// the smallest is returned (and every style's mean in `means`, when given). Throws when
// there are no key poses or no styles.
std::string nearest_style(const std::vector<JointRotations>& key_poses, const StyleVocabulary& vocabulary,
                          std::map<std::string, double>* means = nullptr);

// The nearest-style accuracy of a set of dances: the share of `dances` whose key poses at
// their beats (key_poses_at_beats) are nearest (nearest_style) the style of their label,
// `styles[i]` for dances[i]; 1 when every dance lands on its own style, 0 when none does.
// What `dancenet eval --vocabulary` reports for the generated dances and the ground truth,
// and free validation's "e2e.style_accuracy" / "gt.style_accuracy". Throws
// std::runtime_error when there are no dances, when the counts differ, when a label is not
// a style of `vocabulary` (callers that know the file names check the labels first), and as
// key_poses_at_beats and nearest_style do (a dance without pose vectors or key poses).
double style_accuracy(const std::vector<Sequence>& dances, const std::vector<std::string>& styles,
                      const StyleVocabulary& vocabulary);

}  // namespace dancenet::eval
