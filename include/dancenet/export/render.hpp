// The software renderer behind every picture of a dance (the PNG contact sheet, the video):
// the procedural capsule body (body_mesh.hpp) posed by forward kinematics, projected
// orthographically, triangles filled with a z-buffer and Lambert shading, over a checkered
// floor at y = 0 that fades into the background with distance, with the body's shadow cast
// straight down onto it, N×N supersampled.
//
// The camera faces the character's front (the SMPL body faces +z), swung `yaw_degrees`
// toward +x (the character's left) and raised `elevation_degrees`, the world point `target`
// at the image centre. Left body parts are warm red, right ones blue, the centre grey
// (side_colour), so a viewer facing the character sees its left side on the image's right.
// The floor's tiles are fixed in the world, so a camera that moves shows it.
#pragma once

#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/png.hpp"
#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

namespace dancenet::exporter {

struct View {
  Eigen::Vector3f target{0, 0.95f, 0};  // world point at the image centre
  float yaw_degrees = 25;               // camera azimuth from the front
  float elevation_degrees = 10;         // camera height angle
  float metres_high = 2.3f;             // world height the image shows
  int supersample = 2;                  // samples per pixel along each axis (1..4)
};

// Draws one frame of motions on one skeleton. The body is built once; render() is const and
// may run on many threads at once.
class PoseRenderer {
 public:
  explicit PoseRenderer(const motion::Skeleton& skeleton);
  // Frame `frame` of `motion` (whose skeleton is the constructor's) as a width × height
  // image, 16..4096 pixels each way. Throws std::runtime_error on a size or frame outside
  // those ranges.
  Image render(const motion::Motion& motion, int frame, const View& view, int width, int height) const;

 private:
  BodyMesh body_;
};

}  // namespace dancenet::exporter
