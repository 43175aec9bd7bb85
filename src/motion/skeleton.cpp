// Skeleton loading, validation and name lookup.
#include "dancenet/motion/skeleton.hpp"

#include "dancenet/core/json_file.hpp"
#include "dancenet/core/resources.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <stdexcept>

namespace dancenet::motion {

int Skeleton::index(const std::string& name) const {
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j);
  return -1;
}

void validate_skeleton(const Skeleton& s, const std::string& what) {
  const size_t J = s.parents.size();
  if (J == 0) throw std::runtime_error(what + ": skeleton has no joints");
  if (J > 10000) throw std::runtime_error(what + ": skeleton has an absurd number of joints (" + std::to_string(J) + ")");
  if (s.names.size() != J || s.offsets.size() != J)
    throw std::runtime_error(what + ": skeleton has " + std::to_string(J) + " parents but " +
                             std::to_string(s.names.size()) + " names and " +
                             std::to_string(s.offsets.size()) + " offsets");
  if (s.parents[0] != -1) throw std::runtime_error(what + ": joint 0 must be the root (parent -1)");
  std::set<std::string> seen;
  for (size_t j = 0; j < J; ++j) {
    if (j > 0 && (s.parents[j] < 0 || s.parents[j] >= static_cast<int>(j)))
      throw std::runtime_error(what + ": joint " + std::to_string(j) + " (" + s.names[j] +
                               ") has parent " + std::to_string(s.parents[j]) +
                               "; parents must come before their children");
    if (!s.offsets[j].allFinite())
      throw std::runtime_error(what + ": joint " + s.names[j] + " has a non-finite offset");
    if (!seen.insert(s.names[j]).second)
      throw std::runtime_error(what + ": joint name '" + s.names[j] + "' appears twice");
  }
}

std::vector<std::vector<int>> children(const Skeleton& s) {
  std::vector<std::vector<int>> c(s.joints());
  for (int j = 1; j < s.joints(); ++j) c[s.parents[j]].push_back(j);
  return c;
}

Skeleton load_skeleton(const std::string& path) {
  const nlohmann::json j = core::read_json_file(path, "skeleton file");
  Skeleton s;
  try {
    s.names = j.at("joints").get<std::vector<std::string>>();
    s.parents = j.at("parents").get<std::vector<int>>();
    for (const auto& o : j.at("offsets")) {
      auto v = o.get<std::vector<float>>();
      if (v.size() != 3) throw std::runtime_error("an offset does not have 3 numbers");
      s.offsets.emplace_back(v[0], v[1], v[2]);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": bad skeleton JSON (" + e.what() + ")");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": bad skeleton JSON (" + e.what() + ")");
  }
  validate_skeleton(s, path);
  return s;
}

const Skeleton& smpl_skeleton() {
  static const Skeleton s = load_skeleton(core::resource_path("data/smpl_skeleton.json"));
  return s;
}

}  // namespace dancenet::motion
