// The authored move library: every family's base moves in their variants, rendered from
// their phrases into Moves (sampled, limited, finished). See synth/authored_moves.hpp.
#include "dancenet/synth/authored_moves.hpp"

#include "authored_phrase.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::synth {
namespace authored {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;

// The tempo range (BPM) of each style's songs, as the song plans draw them (score.cpp).
constexpr float kStyleTempo[kStyleCount][2] = {{118, 130}, {80, 100}, {105, 160}, {90, 150}, {92, 125}, {80, 96}};

// A move's tempo range from the styles it suits (weight ≥ 0.3): their songs' tempi with a
// 10 % margin, the natural tempo their weighted centre; `cap` (if > 0) limits the top.
void set_tempo(Move& m, float cap) {
  float lo = 1e9f, hi = 0, sum = 0, weight = 0;
  for (int s = 0; s < kStyleCount; ++s) {
    const float w = m.style_weight[s];
    sum += w * 0.5f * (kStyleTempo[s][0] + kStyleTempo[s][1]);
    weight += w;
    if (w >= 0.3f) {
      lo = std::min(lo, kStyleTempo[s][0]);
      hi = std::max(hi, kStyleTempo[s][1]);
    }
  }
  if (weight <= 0 || hi == 0) throw std::runtime_error("authored move '" + m.name + "' suits no style");
  m.min_bpm = 0.9f * lo;
  m.max_bpm = 1.1f * hi;
  if (cap > 0) m.max_bpm = std::min(m.max_bpm, cap);
  m.natural_bpm = std::clamp(sum / weight, m.min_bpm, m.max_bpm);
  m.min_bpm = std::min(m.min_bpm, m.natural_bpm);
}

const char* direction_name(float dir) {
  static const std::pair<float, const char*> names[] = {
      {0, "forward"}, {45, "diagonal"}, {90, "side"}, {135, "back_diagonal"}, {180, "back"}};
  for (const auto& [d, n] : names)
    if (dir == d) return n;
  throw std::runtime_error("authored variant direction " + std::to_string(dir) + " has no name");
}

}  // namespace

std::vector<Params> variant_params(const BaseMove& base) {
  std::vector<Params> out(1);
  const std::pair<unsigned, Params> flags[] = {
      {kLow, {-1, Level::Low, 1, Speed::Normal}},    {kHigh, {-1, Level::High, 1, Speed::Normal}},
      {kBig, {-1, Level::Default, 1.3f, Speed::Normal}}, {kSmall, {-1, Level::Default, 0.7f, Speed::Normal}},
      {kHalf, {-1, Level::Default, 1, Speed::Half}},  {kDouble, {-1, Level::Default, 1, Speed::Double}}};
  for (const auto& [flag, params] : flags)
    if (base.variants & flag) out.push_back(params);
  for (float d : base.dirs) out.push_back({d, Level::Default, 1, Speed::Normal});
  return out;
}

std::string move_name(MoveFamily family, const BaseMove& base, const Params& a) {
  std::string name = std::string(move_family_name(family)) + "/" + base.name;
  if (a.dir >= 0) name += std::string("/") + direction_name(a.dir);
  if (a.level != Level::Default) name += a.level == Level::Low ? "/low" : "/high";
  if (a.size != 1) name += a.size > 1 ? "/big" : "/small";
  if (a.speed != Speed::Normal) name += a.speed == Speed::Half ? "/half" : "/double";
  return name;
}

Phrase build_phrase(const BaseMove& base, const Params& params) {
  Phrase p(base.beats, params);
  base.build(p, params);
  p.apply_size_and_speed();
  return p;
}

Move render_move(MoveFamily family, const BaseMove& base, const Params& params) {
  const Phrase p = build_phrase(base, params);
  Move m;
  m.name = move_name(family, base, params);
  m.family = family;
  m.beats = p.beats();
  m.style_weight = base.styles;
  m.accent = p.is_accent();
  set_tempo(m, p.max_bpm_cap());
  const int n = m.samples();
  std::vector<PoseChannels> c(n);
  std::vector<float> heading(n);
  for (int s = 0; s < n; ++s) {
    c[s] = p.channels_at(float(s) / kSamplesPerBeat, &heading[s]);
    clamp_to_limits(c[s]);
  }
  // The move's frame: the first sample faces +z above the origin, so the whole move is
  // turned back by the heading of the first sample's pelvis (where its +z points).
  const Eigen::Vector3f f0 = Eigen::AngleAxisf(heading[0] * kDeg, Eigen::Vector3f::UnitY()) *
                             (joint_rotation(c[0], kPelvis) * Eigen::Vector3f::UnitZ());
  const float h0 = std::atan2(f0.x(), f0.z()) / kDeg;
  const float ch = std::cos(-h0 * kDeg), sh = std::sin(-h0 * kDeg);
  m.rotations.resize(n);
  m.root.resize(n);
  for (int s = 0; s < n; ++s) {
    for (int j = 0; j < kMoveJoints; ++j) m.rotations[s][j] = joint_rotation(c[s], j);
    m.rotations[s][kPelvis] =
        (Eigen::Quaternionf(Eigen::AngleAxisf((heading[s] - h0) * kDeg, Eigen::Vector3f::UnitY())) * m.rotations[s][kPelvis])
            .normalized();
    const float dx = c[s][kRootX] - c[0][kRootX], dz = c[s][kRootZ] - c[0][kRootZ];
    m.root[s] = {ch * dx + sh * dz, p.lift_at(float(s) / kSamplesPerBeat, m.natural_bpm), -sh * dx + ch * dz};
  }
  finish_move(m);
  return m;
}

const std::vector<Family>& authored_families() {
  static const std::vector<Family> families = {
      {MoveFamily::Step, step_moves()},   {MoveFamily::Travel, travel_moves()}, {MoveFamily::Turn, turn_moves()},
      {MoveFamily::Jump, jump_moves()},   {MoveFamily::Arms, arm_moves()},      {MoveFamily::Isolation, isolation_moves()}};
  return families;
}

}  // namespace authored

const std::vector<Move>& authored_moves() {
  static const std::vector<Move> moves = [] {
    std::vector<Move> out;
    for (const authored::Family& f : authored::authored_families())
      for (const authored::BaseMove& b : f.bases)
        for (const authored::Params& p : authored::variant_params(b)) out.push_back(authored::render_move(f.family, b, p));
    return out;
  }();
  return moves;
}

}  // namespace dancenet::synth
