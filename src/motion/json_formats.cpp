// PhantomDance motion JSON (Unity frame, world rotations) and our superset of it.
#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/json_file.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace dancenet::motion {
namespace {

using nlohmann::json;

constexpr size_t kMaxFrames = 10'000'000;  // ~46 hours at 60 fps: anything above is corrupt

const json& field(const json& j, const char* name, const std::string& path) {
  if (!j.is_object()) throw std::runtime_error(path + ": top level is not a JSON object");
  auto it = j.find(name);
  if (it == j.end()) throw std::runtime_error(path + ": missing field '" + name + "'");
  return *it;
}

float number(const json& v, const std::string& path, const char* name) {
  if (!v.is_number()) throw std::runtime_error(path + ": '" + name + "' holds a non-number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw std::runtime_error(path + ": '" + name + "' holds a non-finite number");
  return static_cast<float>(d);
}

// Rows of `width` numbers: T×width (inner = false) or T×N×width with N given (inner = true).
std::vector<float> read_rows(const json& a, size_t frames, size_t n, size_t width, const std::string& path,
                             const char* name) {
  if (!a.is_array()) throw std::runtime_error(path + ": '" + name + "' is not an array");
  if (a.size() != frames)
    throw std::runtime_error(path + ": '" + name + "' has " + std::to_string(a.size()) + " frames, expected " +
                             std::to_string(frames));
  std::vector<float> out;
  out.reserve(frames * n * width);
  auto read_vec = [&](const json& v, size_t t) {
    if (!v.is_array() || v.size() != width)
      throw std::runtime_error(path + ": '" + name + "' frame " + std::to_string(t) + " has an entry that is not " +
                               std::to_string(width) + " numbers");
    for (const auto& x : v) out.push_back(number(x, path, name));
  };
  for (size_t t = 0; t < frames; ++t) {
    if (n == 0) {
      read_vec(a[t], t);
      continue;
    }
    if (!a[t].is_array() || a[t].size() != n)
      throw std::runtime_error(path + ": '" + name + "' frame " + std::to_string(t) + " has " +
                               std::to_string(a[t].is_array() ? a[t].size() : 0) + " joints, expected " +
                               std::to_string(n));
    for (const auto& v : a[t]) read_vec(v, t);
  }
  return out;
}

size_t frame_count(const json& roots, const std::string& path) {
  if (!roots.is_array()) throw std::runtime_error(path + ": 'root_positions' is not an array");
  if (roots.empty()) throw std::runtime_error(path + ": no frames");
  if (roots.size() > kMaxFrames) throw std::runtime_error(path + ": absurd frame count " + std::to_string(roots.size()));
  return roots.size();
}

// Unit quaternions from xyzw rows; tolerates small drift, rejects anything else.
std::vector<Eigen::Quaternionf> quaternions(const std::vector<float>& v, const std::string& path, const char* name) {
  std::vector<Eigen::Quaternionf> q(v.size() / 4);
  for (size_t i = 0; i < q.size(); ++i) {
    q[i] = Eigen::Quaternionf(v[4 * i + 3], v[4 * i], v[4 * i + 1], v[4 * i + 2]);
    const float n = q[i].norm();
    if (std::abs(n - 1.0f) > 0.05f)
      throw std::runtime_error(path + ": '" + name + "' entry " + std::to_string(i) +
                               " is not a unit quaternion (norm " + std::to_string(n) + ")");
    q[i].coeffs() /= n;
  }
  return q;
}

std::string canonical(std::string s) {
  std::string out;
  for (char c : s)
    if (c != '_' && c != ' ') out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (out.rfind("mavg", 0) == 0) out = out.substr(4);
  return out;
}

// For each name, its index in `skeleton` (exact, then canonical match); throws for unknown.
std::vector<int> match_bones(const std::vector<std::string>& names, const Skeleton& skeleton, const std::string& path) {
  std::vector<int> map;
  for (const auto& n : names) {
    int j = skeleton.index(n);
    if (j < 0)
      for (int k = 0; k < skeleton.joints(); ++k)
        if (canonical(skeleton.names[k]) == canonical(n)) j = k;
    if (j < 0) throw std::runtime_error(path + ": unknown joint '" + n + "' (not an SMPL joint name)");
    if (std::find(map.begin(), map.end(), j) != map.end())
      throw std::runtime_error(path + ": joint '" + n + "' appears twice");
    map.push_back(j);
  }
  if (static_cast<int>(map.size()) != skeleton.joints())
    throw std::runtime_error(path + ": has " + std::to_string(map.size()) + " bones, the SMPL skeleton " +
                             std::to_string(skeleton.joints()));
  return map;
}

json quat_json(const Eigen::Quaternionf& q) { return json::array({q.x(), q.y(), q.z(), q.w()}); }
json vec_json(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }

// Unity ⇄ ours: a mirror of x, its own inverse.
Eigen::Vector3f mirror(const Eigen::Vector3f& p) { return {-p.x(), p.y(), p.z()}; }
Eigen::Quaternionf mirror(const Eigen::Quaternionf& q) { return Eigen::Quaternionf(q.w(), q.x(), -q.y(), -q.z()); }

// The strings of `b`, the field `key` of the file at `path` (both named in errors): a
// non-empty list.
std::vector<std::string> string_list(const json& b, const std::string& path, const char* key) {
  const std::string quoted = std::string("'") + key + "'";
  if (!b.is_array() || b.empty()) throw std::runtime_error(path + ": " + quoted + " is not a non-empty array");
  if (b.size() > 10000) throw std::runtime_error(path + ": absurd bone count " + std::to_string(b.size()));
  std::vector<std::string> names;
  for (const auto& n : b) {
    if (!n.is_string()) throw std::runtime_error(path + ": " + quoted + " holds a non-string");
    names.push_back(n.get<std::string>());
  }
  return names;
}

// The bone list: `bone_name`, or `name` as the older release of PhantomDance's Unity
// toolkit writes it; a file with both must list the same bones in each. Beside a
// `bone_name`, a `name` that is not a list (a title, say) is not a bone list and is ignored.
std::vector<std::string> names_of(const json& j, const std::string& path) {
  if (!j.is_object()) throw std::runtime_error(path + ": top level is not a JSON object");
  const auto bone_name = j.find("bone_name"), name = j.find("name");
  if (bone_name == j.end() && name == j.end())
    throw std::runtime_error(path + ": missing field 'bone_name' (or 'name')");
  if (name == j.end() || (bone_name != j.end() && !name->is_array()))
    return string_list(*bone_name, path, "bone_name");
  const std::vector<std::string> names = string_list(*name, path, "name");
  if (bone_name != j.end() && string_list(*bone_name, path, "bone_name") != names)
    throw std::runtime_error(path + ": 'bone_name' and 'name' list different bones");
  return names;
}

}  // namespace

Motion read_phantomdance(const std::string& path) {
  const json j = core::read_json_file(path, "motion file");
  const auto names = names_of(j, path);
  const Skeleton& smpl = smpl_skeleton();
  const auto map = match_bones(names, smpl, path);
  const size_t T = frame_count(field(j, "root_positions", path), path), N = names.size();
  const auto roots = read_rows(field(j, "root_positions", path), T, 0, 3, path, "root_positions");
  const auto world_in = quaternions(read_rows(field(j, "rotations", path), T, N, 4, path, "rotations"), path, "rotations");
  Motion m;
  m.skeleton = smpl;
  m.fps = 30.0f;
  std::vector<Eigen::Quaternionf> world(T * N);
  for (size_t t = 0; t < T; ++t) {
    m.root_positions.push_back(mirror(Eigen::Vector3f(roots[3 * t], roots[3 * t + 1], roots[3 * t + 2])));
    for (size_t b = 0; b < N; ++b) world[t * N + map[b]] = mirror(world_in[t * N + b]);
  }
  m.local_rotations = world_to_local(m.skeleton, world);
  for (auto& q : m.local_rotations) q = qnormalise(q);
  return m;
}

void write_phantomdance(const std::string& path, const Motion& m) {
  validate_motion(m, path);
  // PhantomDance bones are SMPL's; they are written in the motion's own order.
  match_bones(m.skeleton.names, smpl_skeleton(), path + " (writing)");
  const WorldPose w = forward_kinematics(m);
  const int J = m.skeleton.joints();
  json roots = json::array(), rots = json::array();
  for (int t = 0; t < m.frames(); ++t) {
    roots.push_back(vec_json(mirror(m.root_positions[t])));
    json frame = json::array();
    for (int jj = 0; jj < J; ++jj) frame.push_back(quat_json(mirror(w.rotations[size_t(t) * J + jj])));
    rots.push_back(std::move(frame));
  }
  json out = {{"bone_name", m.skeleton.names}, {"root_positions", roots}, {"rotations", rots}};
  core::write_file_atomically(path, out.dump());
}

Motion read_motion_json(const std::string& path) {
  const json j = core::read_json_file(path, "motion file");
  const auto names = names_of(j, path);
  Motion m;
  m.fps = number(field(j, "fps", path), path, "fps");
  if (!(m.fps > 0) || m.fps > 10000) throw std::runtime_error(path + ": bad fps " + std::to_string(m.fps));
  const size_t N = names.size();
  if (j.contains("parents") || j.contains("offsets")) {
    m.skeleton.names = names;
    try {
      m.skeleton.parents = field(j, "parents", path).get<std::vector<int>>();
    } catch (const json::exception&) {
      throw std::runtime_error(path + ": 'parents' is not a list of integers");
    }
    const auto off = read_rows(field(j, "offsets", path), N, 0, 3, path, "offsets");
    for (size_t k = 0; k < N; ++k) m.skeleton.offsets.emplace_back(off[3 * k], off[3 * k + 1], off[3 * k + 2]);
    validate_skeleton(m.skeleton, path);
  } else {
    const Skeleton& smpl = smpl_skeleton();
    const auto map = match_bones(names, smpl, path);
    for (size_t k = 0; k < N; ++k)
      if (map[k] != static_cast<int>(k))
        throw std::runtime_error(path + ": without 'parents', bones must be SMPL's in SMPL order");
    m.skeleton = smpl;
  }
  const size_t T = frame_count(field(j, "root_positions", path), path);
  const auto roots = read_rows(field(j, "root_positions", path), T, 0, 3, path, "root_positions");
  for (size_t t = 0; t < T; ++t) m.root_positions.emplace_back(roots[3 * t], roots[3 * t + 1], roots[3 * t + 2]);
  if (j.contains("local_rotations")) {
    m.local_rotations = quaternions(read_rows(j["local_rotations"], T, N, 4, path, "local_rotations"), path, "local_rotations");
  } else {
    m.local_rotations = world_to_local(
        m.skeleton, quaternions(read_rows(field(j, "rotations", path), T, N, 4, path, "rotations"), path, "rotations"));
    for (auto& q : m.local_rotations) q = qnormalise(q);
  }
  if (j.contains("beats")) {
    const json& b = j["beats"];
    if (!b.is_array()) throw std::runtime_error(path + ": 'beats' is not an array");
    for (const auto& x : b) m.beats.push_back(number(x, path, "beats"));
  }
  validate_motion(m, path);
  return m;
}

namespace {

json curves_json(const CurveFit& fit, const Motion& m, const std::string& path) {
  const size_t C = size_t(7 * m.skeleton.joints());
  if (fit.intervals.empty() || size_t(fit.parameters()) != C)
    throw std::runtime_error("cannot write '" + path + "': the curves have " + std::to_string(fit.parameters()) +
                             " parameters, the skeleton needs " + std::to_string(C));
  const double origin = fit.intervals.front().begin_s;
  json intervals = json::array();
  for (const CurveInterval& iv : fit.intervals) {
    if (iv.curves.size() != C) throw std::runtime_error("cannot write '" + path + "': an interval has the wrong curve count");
    json f = {{"begin_s", iv.begin_s - origin}, {"end_s", iv.end_s - origin}};
    const char* names[] = {"p1", "u2", "p2", "u3", "p3", "p4", "s1", "s2", "s3", "s4"};
    for (int k = 0; k < 10; ++k) {
      json column = json::array();
      for (const HermiteCurve& c : iv.curves) {
        const float v[] = {c.p1, c.u2, c.p2, c.u3, c.p3, c.p4, c.s1, c.s2, c.s3, c.s4};
        column.push_back(v[k]);
      }
      f[names[k]] = std::move(column);
    }
    intervals.push_back(std::move(f));
  }
  return {{"layout", "pose vector: 7 per joint, position x y z then rotation x y z w"}, {"intervals", intervals}};
}

}  // namespace

void write_motion_json(const std::string& path, const Motion& m, const CurveFit* curves, const std::string& song,
                       const MusicBars& bars) {
  validate_motion(m, path);
  const WorldPose w = forward_kinematics(m);
  const int J = m.skeleton.joints();
  json roots = json::array(), rots = json::array(), locals = json::array(), joints = json::array(),
       offsets = json::array();
  for (const auto& o : m.skeleton.offsets) offsets.push_back(vec_json(o));
  for (int t = 0; t < m.frames(); ++t) {
    roots.push_back(vec_json(m.root_positions[t]));
    json fr = json::array(), fl = json::array(), fp = json::array();
    for (int k = 0; k < J; ++k) {
      const size_t i = size_t(t) * J + k;
      fr.push_back(quat_json(w.rotations[i]));
      fl.push_back(quat_json(m.local_rotations[i]));
      fp.push_back(vec_json(w.positions[i]));
    }
    rots.push_back(std::move(fr));
    locals.push_back(std::move(fl));
    joints.push_back(std::move(fp));
  }
  json out = {{"bone_name", m.skeleton.names}, {"root_positions", roots},   {"rotations", rots},
              {"fps", m.fps},                  {"beats", m.beats},          {"parents", m.skeleton.parents},
              {"offsets", offsets},            {"local_rotations", locals}, {"joint_positions", joints}};
  if (curves) out["curves"] = curves_json(*curves, m, path);
  if (!song.empty()) out["song"] = song;
  if (!bars.downbeats.empty()) out["bars"] = bars.downbeats;
  if (!bars.phrase_starts.empty()) out["phrases"] = bars.phrase_starts;
  core::write_file_atomically(path, out.dump());
}

}  // namespace dancenet::motion
