// BVH reader and writer (Biovision hierarchy + motion). The reader takes any skeleton;
// see formats.hpp for how it treats position channels.
#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dancenet::motion {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;
constexpr float kCm = 0.01f;

enum Channel { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct BvhJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3f offset = Eigen::Vector3f::Zero();
  std::vector<Channel> channels;
  int first = 0;  // index of its first channel in a frame row
  bool has_position() const {
    for (Channel c : channels)
      if (c <= kZpos) return true;
    return false;
  }
};

// Keywords and channel names match ignoring case ("End site", "XPOSITION").
bool same_word(const std::string& a, const char* b) { return core::to_lower(a) == core::to_lower(b); }

// s without trailing whitespace.
std::string trim_right(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

class Tokens {
 public:
  Tokens(const std::string& text, const std::string& path) : s_(text), path_(path) {}
  bool done() {
    skip();
    return i_ >= s_.size();
  }
  std::string next(const char* expecting) {
    skip();
    if (i_ >= s_.size()) throw std::runtime_error(path_ + ": truncated (expected " + expecting + ")");
    const size_t b = i_;
    while (i_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    return s_.substr(b, i_ - b);
  }
  // The rest of the line, trimmed: a joint name, which some exporters write with spaces
  // (3ds Max's "Bip01 L Thigh").
  std::string line(const char* expecting) {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
    const size_t b = i_;
    while (i_ < s_.size() && s_[i_] != '\n' && s_[i_] != '\r') ++i_;
    std::string t = trim_right(s_.substr(b, i_ - b));
    if (t.empty()) throw std::runtime_error(path_ + ": missing " + expecting);
    return t;
  }
  // Keywords are matched ignoring case ("End site", "MOTION"); a keyword ending in ':' may
  // be written against its number ("Frames:120").
  void expect(const char* word) {
    skip();
    const size_t n = std::strlen(word);
    const bool colon = word[n - 1] == ':';
    const size_t b = i_;
    size_t e = b;
    while (e < s_.size() && !std::isspace(static_cast<unsigned char>(s_[e])) && !(colon && e > b && s_[e - 1] == ':')) ++e;
    if (e == b) throw std::runtime_error(path_ + ": truncated (expected " + word + ")");
    if (!same_word(s_.substr(b, e - b), word))
      throw std::runtime_error(path_ + ": expected '" + word + "', found '" + s_.substr(b, std::min<size_t>(e - b, 40)) + "'");
    i_ = e;
  }
  float number(const char* what) {
    skip();
    if (i_ >= s_.size()) throw std::runtime_error(path_ + ": truncated (expected " + what + ")");
    float v = 0;
    const char* b = s_.data() + i_;
    if (*b == '+') ++b;
    auto [p, ec] = std::from_chars(b, s_.data() + s_.size(), v);
    if (ec != std::errc() || (p < s_.data() + s_.size() && !std::isspace(static_cast<unsigned char>(*p))))
      throw std::runtime_error(path_ + ": bad number for " + what + " near '" + s_.substr(i_, 20) + "'");
    if (!std::isfinite(v)) throw std::runtime_error(path_ + ": non-finite number for " + what);
    i_ = p - s_.data();
    return v;
  }
  // Bytes not yet read.
  size_t remaining() const { return s_.size() - i_; }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  const std::string& s_;
  const std::string& path_;
  size_t i_ = 0;
};

Channel parse_channel(const std::string& t, const std::string& path) {
  static const char* names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int c = 0; c < 6; ++c)
    if (same_word(t, names[c])) return static_cast<Channel>(c);
  throw std::runtime_error(path + ": unknown channel '" + t.substr(0, 40) + "'");
}

void parse_joint(Tokens& tok, std::vector<BvhJoint>& joints, int parent, int& channel_count, const std::string& path,
                 int depth) {
  if (depth > 1000) throw std::runtime_error(path + ": hierarchy nested absurdly deep");
  if (joints.size() > 10000) throw std::runtime_error(path + ": absurd joint count");
  BvhJoint j;
  j.name = tok.line("joint name");
  j.parent = parent;
  if (j.name.back() == '{') {  // "JOINT name {" on one line
    j.name = trim_right(j.name.substr(0, j.name.size() - 1));
    if (j.name.empty()) throw std::runtime_error(path + ": a joint without a name");
  } else {
    tok.expect("{");
  }
  tok.expect("OFFSET");
  for (int k = 0; k < 3; ++k) j.offset[k] = tok.number("OFFSET");
  tok.expect("CHANNELS");
  const float n = tok.number("channel count");
  if (n < 0 || n > 6 || n != std::floor(n)) throw std::runtime_error(path + ": joint " + j.name + " has a bad channel count");
  for (int k = 0; k < int(n); ++k) j.channels.push_back(parse_channel(tok.next("channel"), path));
  j.first = channel_count;
  channel_count += int(n);
  const int me = static_cast<int>(joints.size());
  joints.push_back(j);
  for (;;) {
    const std::string t = tok.next("JOINT, End Site or }");
    if (t == "}") return;
    if (same_word(t, "JOINT")) {
      parse_joint(tok, joints, me, channel_count, path, depth + 1);
    } else if (same_word(t, "End")) {
      tok.expect("Site");
      tok.expect("{");
      tok.expect("OFFSET");
      for (int k = 0; k < 3; ++k) tok.number("End Site OFFSET");
      tok.expect("}");
    } else {
      throw std::runtime_error(path + ": unexpected '" + t.substr(0, 40) + "' in joint " + j.name);
    }
  }
}

Eigen::Quaternionf axis_rotation(Channel c, float degrees) {
  const Eigen::Vector3f axis = c == kXrot ? Eigen::Vector3f::UnitX() : c == kYrot ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
  return Eigen::Quaternionf(Eigen::AngleAxisf(degrees * kDeg, axis));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size <= 0) throw std::runtime_error(path + ": empty file");
  if (size > (std::streamoff(2) << 30)) throw std::runtime_error(path + ": absurdly large BVH file");
  in.seekg(0);
  std::string s(static_cast<size_t>(size), '\0');
  in.read(s.data(), size);
  return s;
}

// BVH lists joints depth first; a file of the SMPL skeleton (by names) comes back in
// SMPL's order, so writing and reading our skeleton is the identity.
Motion smpl_order_if_smpl(Motion m) {
  const Skeleton& smpl = smpl_skeleton();
  if (m.skeleton.joints() != smpl.joints()) return m;
  std::vector<int> from(smpl.joints());
  for (int i = 0; i < smpl.joints(); ++i)
    if ((from[i] = m.skeleton.index(smpl.names[i])) < 0) return m;
  for (int i = 1; i < smpl.joints(); ++i)
    if (m.skeleton.parents[from[i]] != from[smpl.parents[i]]) return m;  // same names, other tree
  Motion r = m;
  const int J = smpl.joints();
  r.skeleton.names = smpl.names;
  r.skeleton.parents = smpl.parents;
  for (int i = 0; i < J; ++i) r.skeleton.offsets[i] = m.skeleton.offsets[from[i]];
  for (int t = 0; t < m.frames(); ++t)
    for (int i = 0; i < J; ++i) r.rotation(t, i) = m.rotation(t, from[i]);
  return r;
}

}  // namespace

Motion read_bvh(const std::string& path) {
  std::string text = read_text(path);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte-order mark (Windows tools)
  Tokens tok(text, path);
  tok.expect("HIERARCHY");
  tok.expect("ROOT");
  std::vector<BvhJoint> joints;
  int C = 0;
  parse_joint(tok, joints, -1, C, path, 0);
  tok.expect("MOTION");
  tok.expect("Frames:");
  const float frames_f = tok.number("frame count");
  tok.expect("Frame");
  tok.expect("Time:");
  const float dt = tok.number("frame time");
  if (frames_f < 1 || frames_f != std::floor(frames_f)) throw std::runtime_error(path + ": bad frame count");
  if (frames_f > 1e9f) throw std::runtime_error(path + ": absurd frame count");
  if (!(dt > 1e-5f) || dt > 10) throw std::runtime_error(path + ": bad frame time " + std::to_string(dt));
  const size_t T = static_cast<size_t>(frames_f);
  // Every value takes at least 2 bytes ("0 "), so a larger count is a lie.
  if (C > 0 && T * C > tok.remaining() / 2 + 1)
    throw std::runtime_error(path + ": truncated: " + std::to_string(T) + " frames of " + std::to_string(C) +
                             " channels do not fit in the file");
  std::vector<float> data(T * C);
  for (size_t i = 0; i < data.size(); ++i) data[i] = tok.number("frame data");
  // Whole frames after the declared count are an exporter's off-by-one (assimp's test file
  // Boxing_Toes.bvh declares 3069 frames and holds 3070): the declared frames are kept, as
  // the header is what every reader agrees on. A partial frame is corruption.
  size_t extra = 0;
  for (; !tok.done(); ++extra) tok.number("frame data");
  if (C == 0 ? extra > 0 : extra % C != 0)
    throw std::runtime_error(path + ": more frame data than the " + std::to_string(T) +
                             " frames declared, and not whole frames (" + std::to_string(extra) + " extra values)");

  // Position channels: replace or add (one decision per file, see formats.hpp).
  double d_replace = 0, d_add = 0;
  for (const auto& j : joints) {
    if (!j.has_position()) continue;
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (size_t k = 0; k < j.channels.size(); ++k)
      if (j.channels[k] <= kZpos) c[j.channels[k]] = data[j.first + k];
    d_replace += (c - j.offset).norm();
    d_add += c.norm();
  }
  const bool replace = d_replace < d_add;

  const int J = static_cast<int>(joints.size());
  std::vector<Eigen::Quaternionf> rot(T * J);
  std::vector<Eigen::Vector3f> pos(T * J);  // the joint's translation from its parent, cm
  for (size_t t = 0; t < T; ++t) {
    const float* row = &data[t * C];
    for (int j = 0; j < J; ++j) {
      const auto& bj = joints[j];
      Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
      Eigen::Vector3f p = bj.offset;
      if (replace && bj.has_position()) p.setZero();
      for (size_t k = 0; k < bj.channels.size(); ++k) {
        const Channel ch = bj.channels[k];
        if (ch <= kZpos) {
          p[ch] += row[bj.first + k];
        } else {
          q = q * axis_rotation(ch, row[bj.first + k]);
        }
      }
      rot[t * J + j] = qnormalise(q);
      pos[t * J + j] = p;
    }
  }

  // Fold a root into its only child when that child carries the translation.
  int first = 0;
  const auto kids = [&](int p) {
    std::vector<int> k;
    for (int j = 0; j < J; ++j)
      if (joints[j].parent == p) k.push_back(j);
    return k;
  };
  if (auto k0 = kids(0); J > 1 && k0.size() == 1 && joints[k0[0]].has_position()) {
    first = k0[0];
    for (size_t t = 0; t < T; ++t) {
      pos[t * J + first] = pos[t * J] + rot[t * J] * pos[t * J + first];
      rot[t * J + first] = rot[t * J] * rot[t * J + first];
    }
  }

  Motion m;
  m.fps = 1.0f / dt;
  // Snap rates written with few digits (0.0333333, 0.016667) to the integer they mean.
  if (std::abs(m.fps - std::round(m.fps)) < 0.01f) m.fps = std::round(m.fps);
  std::vector<int> new_index(J, -1);
  for (int j = first; j < J; ++j) {
    new_index[j] = static_cast<int>(m.skeleton.names.size());
    m.skeleton.names.push_back(joints[j].name);
    m.skeleton.parents.push_back(j == first ? -1 : new_index[joints[j].parent]);
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (size_t t = 0; t < T; ++t) mean += pos[t * J + j];
    m.skeleton.offsets.push_back(j == first ? Eigen::Vector3f(joints[j].offset * kCm) : Eigen::Vector3f(mean / float(T) * kCm));
  }
  validate_skeleton(m.skeleton, path);
  const int JN = m.skeleton.joints();
  m.local_rotations.resize(T * JN);
  for (size_t t = 0; t < T; ++t) {
    m.root_positions.push_back(pos[t * J + first] * kCm);
    for (int j = first; j < J; ++j) m.local_rotations[t * JN + new_index[j]] = rot[t * J + j];
  }
  return smpl_order_if_smpl(m);
}

namespace {

// R = Rz(a)·Ry(b)·Rx(c) → (a, b, c) in degrees, b in [−90, 90] (motion::euler_xyz).
Eigen::Vector3d euler_zyx_degrees(const Eigen::Quaternionf& qf) {
  const Eigen::Vector3d xyz = euler_xyz(qf.cast<double>());
  return Eigen::Vector3d(xyz[2], xyz[1], xyz[0]) * (180.0 / M_PI);
}

void write_joint(std::ostringstream& o, const Skeleton& s, const std::vector<std::vector<int>>& kids, int j, int depth) {
  const std::string ind(2 * depth, ' ');
  const Eigen::Vector3f off = j == 0 ? Eigen::Vector3f::Zero() : Eigen::Vector3f(s.offsets[j] / kCm);
  o << ind << (j == 0 ? "ROOT " : "JOINT ") << s.names[j] << "\n" << ind << "{\n";
  o << ind << "  OFFSET " << off.x() << " " << off.y() << " " << off.z() << "\n";
  o << ind << (j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                      : "  CHANNELS 3 Zrotation Yrotation Xrotation\n");
  for (int c : kids[j]) write_joint(o, s, kids, c, depth + 1);
  if (kids[j].empty()) {
    // A short end bone along the joint's own offset, so importers draw a visible last bone.
    Eigen::Vector3f e = j == 0 ? Eigen::Vector3f(0, 10, 0) : Eigen::Vector3f(s.offsets[j] / kCm * 0.5f);
    if (e.norm() < 1e-3f) e = Eigen::Vector3f(0, 5, 0);
    o << ind << "  End Site\n" << ind << "  {\n" << ind << "    OFFSET " << e.x() << " " << e.y() << " " << e.z() << "\n"
      << ind << "  }\n";
  }
  o << ind << "}\n";
}

}  // namespace

void write_bvh(const std::string& path, const Motion& m) {
  validate_motion(m, path);
  std::ostringstream o;
  o.precision(7);
  o << "HIERARCHY\n";
  const auto kids = children(m.skeleton);
  write_joint(o, m.skeleton, kids, 0, 0);
  // Frame rows follow the hierarchy's depth-first order, not the joint indices.
  std::vector<int> order, stack = {0};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    for (auto it = kids[j].rbegin(); it != kids[j].rend(); ++it) stack.push_back(*it);
  }
  o << "MOTION\nFrames: " << m.frames() << "\nFrame Time: " << (1.0 / m.fps) << "\n";
  char buf[64];
  for (int t = 0; t < m.frames(); ++t) {
    const Eigen::Vector3f p = m.root_positions[t] / kCm;
    o << p.x() << " " << p.y() << " " << p.z();
    for (int j : order) {
      const Eigen::Vector3d e = euler_zyx_degrees(m.rotation(t, j));
      std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f", e.x(), e.y(), e.z());
      o << buf;
    }
    o << "\n";
  }
  core::write_file_atomically(path, o.str());
}

}  // namespace dancenet::motion
