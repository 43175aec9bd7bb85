// AIST++ motions (.pkl) through the native pickle reader.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "pickle.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dancenet::motion {

namespace {

const pickle::Value& array_field(const pickle::Value& d, const char* key, const std::string& path) {
  const pickle::Ptr v = pickle::get(d, key);
  if (!v) throw std::runtime_error(path + ": missing '" + key + "'");
  if (v->kind != pickle::Value::kArray) throw std::runtime_error(path + ": '" + key + "' is not a numpy array");
  for (double x : v->data)
    if (!std::isfinite(x)) throw std::runtime_error(path + ": '" + key + "' holds a non-finite value");
  return *v;
}

std::string shape_text(const std::vector<int64_t>& s) {
  std::string t = "(";
  for (size_t k = 0; k < s.size(); ++k) t += (k ? ", " : "") + std::to_string(s[k]);
  return t + ")";
}

}  // namespace

Motion read_aistpp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const pickle::Ptr root = pickle::parse(ss.str(), path);
  if (root->kind != pickle::Value::kDict) throw std::runtime_error(path + ": the pickle does not hold a dict");
  const auto& poses = array_field(*root, "smpl_poses", path);
  const auto& trans = array_field(*root, "smpl_trans", path);
  const pickle::Ptr sc = pickle::get(*root, "smpl_scaling");
  if (!sc) throw std::runtime_error(path + ": missing 'smpl_scaling'");
  double scaling;
  if (sc->kind == pickle::Value::kArray && sc->data.size() == 1) {
    scaling = sc->data[0];
  } else if (sc->kind == pickle::Value::kFloat || sc->kind == pickle::Value::kInt) {
    scaling = sc->kind == pickle::Value::kFloat ? sc->f : double(sc->i);
  } else {
    throw std::runtime_error(path + ": 'smpl_scaling' is not one number");
  }
  if (!(scaling > 0) || !std::isfinite(scaling)) throw std::runtime_error(path + ": 'smpl_scaling' is not positive");
  const bool flat = poses.shape.size() == 2 && poses.shape[1] == 72;
  const bool joints = poses.shape.size() == 3 && poses.shape[1] == 24 && poses.shape[2] == 3;
  if (!flat && !joints) throw std::runtime_error(path + ": 'smpl_poses' has shape " + shape_text(poses.shape) + ", expected (T, 72) or (T, 24, 3)");
  const int64_t T = poses.shape[0];
  if (T < 1) throw std::runtime_error(path + ": no frames");
  if (trans.shape != std::vector<int64_t>{T, 3})
    throw std::runtime_error(path + ": 'smpl_trans' has shape " + shape_text(trans.shape) + ", expected (" +
                             std::to_string(T) + ", 3) to match 'smpl_poses'");
  Motion m;
  m.skeleton = smpl_skeleton();
  m.fps = 60.0f;
  for (int64_t t = 0; t < T; ++t) {
    m.root_positions.emplace_back(float(trans.data[3 * t] / scaling), float(trans.data[3 * t + 1] / scaling),
                                  float(trans.data[3 * t + 2] / scaling));
    for (int j = 0; j < 24; ++j) {
      const double* a = &poses.data[t * 72 + 3 * j];
      m.local_rotations.push_back(from_axis_angle(Eigen::Vector3f(float(a[0]), float(a[1]), float(a[2]))));
    }
  }
  validate_motion(m, path);
  return m;
}

std::string aistpp_music_name(const std::string& sequence) {
  std::string name = sequence.substr(sequence.find_last_of('/') == std::string::npos ? 0 : sequence.find_last_of('/') + 1);
  if (const size_t dot = name.find('.'); dot != std::string::npos) name = name.substr(0, dot);
  std::vector<std::string> fields;
  size_t b = 0;
  for (size_t e; (e = name.find('_', b)) != std::string::npos; b = e + 1) fields.push_back(name.substr(b, e - b));
  fields.push_back(name.substr(b));
  if (fields.size() < 5 || fields[4].empty() || fields[4][0] != 'm')
    throw std::runtime_error(sequence + ": not an AIST++ sequence name (expected e.g. gBR_sBM_cAll_d04_mBR0_ch01)");
  return fields[4] + ".wav";
}

}  // namespace dancenet::motion
