// The plain-data view of one dance that every metric of the eval module reads.
//
// The metrics depend on nothing but Eigen: a dance is its joint positions, optionally its
// pose-vector parameters (docs/design.md's T×N×7), its frame rate and the music beat times.
// Values are double so that the metrics agree with numpy/scipy to far below 1e-4.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace dancenet::eval {

struct Sequence {
  std::string name;             // used in error messages ("dance 'x': ...")
  double fps = 30.0;            // frames per second, > 0
  int joints = 0;               // J
  Eigen::MatrixXd positions;    // T × 3J: row t = (x,y,z) of joint 0, joint 1, … (world, metres, +Y up)
  Eigen::MatrixXd parameters;   // T × 7N pose vectors [px,py,pz,qx,qy,qz,qw] per joint; may be empty
  std::vector<double> beats;    // music beat times in seconds (may be empty)

  int frames() const { return static_cast<int>(positions.rows()); }
  Eigen::Vector3d position(int t, int j) const {
    return positions.block<1, 3>(t, 3 * j).transpose();
  }
};

// Throws std::runtime_error naming the sequence when its positions are malformed: fewer
// than `min_frames` frames, a column count other than 3·joints, a non-positive fps, or a
// non-finite value. `what` is the metric asking (for the message).
void check_positions(const Sequence& s, int min_frames, const char* what);

// Throws unless `s` holds the 24 SMPL joints in SMPL order (data/smpl_skeleton.json), which
// the AIST++ features and PFC index by number.
void check_smpl(const Sequence& s, const char* what);

// The sequence's name for messages: "dance 'NAME'" or "dance #index" when unnamed.
std::string describe(const Sequence& s);

// Keeps the first `frames` frames (positions and parameters); the beats are kept as they are.
Sequence crop(const Sequence& s, int frames);

}  // namespace dancenet::eval
