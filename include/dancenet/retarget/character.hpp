// A user's rigged character read from a .glb, .gltf or .vrm file: its node tree at rest, its
// skin, and the file itself, kept as it was so that retargeting can give it back with one
// animation more and nothing else changed.
//
// tinygltf parses and checks the file (container, JSON, buffers, accessors); the skeleton is
// taken from its model. The output is written from the file's own JSON and binary chunk
// (write_character.hpp), not from tinygltf's writer, which would re-encode images and rewrite
// extensions it does not know (VRM's among them).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dancenet::retarget {

// A node's local transform at rest: translation, rotation, uniform scale (the mean of the
// three when the file has a non-uniform one).
struct RestTransform {
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();
  float scale = 1.0f;
};

struct Character {
  std::string path;
  bool binary = false;                 // .glb / .vrm container (else .gltf JSON)
  nlohmann::json document;             // the glTF JSON as read
  std::string bin;                     // the GLB's BIN chunk (buffer 0); empty for .gltf

  std::vector<std::string> names;      // per node ("node<i>" when unnamed)
  std::vector<int> parents;            // per node, -1 for a scene root
  std::vector<RestTransform> rest;     // per node
  std::vector<int> order;              // every node, parents before children
  std::vector<int> joints;             // the skin's joint nodes (the skin with the most joints)
  int animations = 0;                  // how many the file has (the dance is added after them)

  // Per node, its world position (metres, as the file's units and scales make them),
  // rotation and uniform scale at rest (the scene's default pose).
  std::vector<Eigen::Vector3f> world_position;
  std::vector<Eigen::Quaternionf> world_rotation;
  std::vector<float> world_scale;
};

// Reads and checks `path` (.glb, .gltf or .vrm, by content: a file starting with "glTF" is
// binary). Throws std::runtime_error with one line naming the file for a missing, empty,
// truncated or corrupt file, a node tree with cycles or shared children, non-finite or
// degenerate transforms, and a file without a skin ("has no skin: the character must be
// rigged").
Character load_character(const std::string& path);

}  // namespace dancenet::retarget
