// One music–dance pair → its training arrays (see prepare.hpp).
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/segments.hpp"
#include "dancenet/core/json_file.hpp"
#include "dancenet/data/prepare.hpp"
#include "dancenet/data/retarget.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace dancenet::data {

namespace fs = std::filesystem;

namespace {

motion::Motion read_dance(Format format, const std::string& path) {
  switch (format) {
    case Format::kPhantomDance:
    case Format::kSynth: return motion::read_phantomdance(path);
    case Format::kBvh: return retarget_to_smpl(motion::read_bvh(path), path);
    case Format::kAistpp: return motion::read_motion(path);
  }
  throw std::runtime_error(path + ": unknown format");
}

// A pair's written beats (synth: beats/<id>.json's "beats", seconds), checked before they
// become key-pose times: at least 2, finite, strictly increasing and inside the music.
std::vector<double> read_true_beats(const std::string& path, double music_s) {
  const nlohmann::json j = core::read_json_file(path, "true-beats file");
  const auto it = j.is_object() ? j.find("beats") : j.end();
  if (it == j.end() || !it->is_array()) throw std::runtime_error(path + ": no 'beats' array");
  std::vector<double> beats;
  for (const auto& b : *it) {
    if (!b.is_number() || !std::isfinite(b.get<double>()))
      throw std::runtime_error(path + ": beat " + std::to_string(beats.size()) + " is not a finite number");
    beats.push_back(b.get<double>());
  }
  if (beats.size() < kMinBeats) throw std::runtime_error(path + ": fewer than 2 beats");
  for (size_t i = 0; i < beats.size(); ++i) {
    char buf[160];
    if (i > 0 && !(beats[i] > beats[i - 1])) {
      std::snprintf(buf, sizeof buf, ": beats are not increasing (beat %zu at %.3f s after %.3f s)", i, beats[i],
                    beats[i - 1]);
      throw std::runtime_error(path + buf);
    }
    if (beats[i] < 0 || beats[i] > music_s) {
      std::snprintf(buf, sizeof buf, ": beat %zu at %.3f s is outside the music (0 to %.3f s)", i, beats[i], music_s);
      throw std::runtime_error(path + buf);
    }
  }
  return beats;
}

// A retargeted dance must stand: on average the head above the pelvis and both feet below
// it. retarget_to_smpl's world-rotation copy fails this when the source's rest pose is not
// SMPL's T-pose, and such a pair is skipped rather than trained on.
void check_upright(const Eigen::MatrixXf& poses, const std::string& path) {
  constexpr int kHead = 15, kLeftFoot = 10, kRightFoot = 11;
  auto mean_height = [&](int joint) { return poses.col(joint * 7 + 1).mean(); };
  if (!(mean_height(kHead) > 0.2f && mean_height(kLeftFoot) < -0.2f && mean_height(kRightFoot) < -0.2f)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  ": the dance on SMPL is not upright (mean head %.2f m, feet %.2f/%.2f m relative to the pelvis); "
                  "its rest pose differs from SMPL's T-pose",
                  mean_height(kHead), mean_height(kLeftFoot), mean_height(kRightFoot));
    throw std::runtime_error(path + buf);
  }
}

}  // namespace

SongData prepare_pair(const PairSource& pair, const PrepareOptions& o) {
  const fs::path root(o.root);
  const std::string music_path = (root / pair.music).string(), motion_path = (root / pair.motion).string();
  SongData s;
  s.name = pair.name;
  s.music = pair.music;
  s.motion = pair.motion;
  s.style = pair.style;

  const motion::Motion dance = read_dance(o.format, motion_path);
  if (dance.skeleton.joints() != kJoints)
    throw std::runtime_error(motion_path + ": the dance has " + std::to_string(dance.skeleton.joints()) +
                             " joints, training needs the 24 SMPL joints");
  if (dance.frames() < 4) throw std::runtime_error(motion_path + ": the dance has fewer than 4 frames");
  s.fps = dance.fps;
  s.duration_s = dance.duration();

  const audio::Analysis music = audio::analyze_file(music_path);
  if (music.duration() + o.length_tolerance_s < s.duration_s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": music (%.2f s) is shorter than the dance (%.2f s, %s)", music.duration(),
                  s.duration_s, pair.motion.c_str());
    throw std::runtime_error(music_path + buf);
  }
  // Written beats are the truth: where a pair has them they are its beats, and the tracker
  // (the only source for songs without them) is scored against them as a diagnostic.
  if (!pair.true_beats.empty()) s.true_beats = read_true_beats((root / pair.true_beats).string(), music.duration());
  const audio::BeatTrack track = audio::track_beats(music);
  s.tempo_bpm = track.tempo_bpm;
  if (!s.true_beats.empty()) s.beat_f_measure = audio::beat_f_measure(s.true_beats, track.beats);
  const std::vector<double>& beats = s.true_beats.empty() ? track.beats : s.true_beats;
  if (beats.empty()) throw std::runtime_error(music_path + ": no beats found in the music");

  // Beats inside the dance become key frames; keep the beat times whose frame survived
  // key_frames' filtering (inside the motion, at least 3 frames after the previous key).
  const std::vector<int> keys = motion::key_frames(beats, dance.fps, dance.frames());
  size_t k = 0;
  for (double b : beats) {
    if (k < keys.size() && std::lround(b * dance.fps) == keys[k]) {
      s.beats.push_back(b);
      ++k;
    }
  }
  if (s.beats.size() != keys.size())
    throw std::runtime_error(music_path + ": internal error matching beats to key frames");
  if (s.num_beats() < kMinBeats)
    throw std::runtime_error(music_path + ": fewer than 2 beats fall inside the dance (" + pair.motion + ")");

  const Eigen::MatrixXf poses = motion::to_pose_vectors(dance);  // T × 168
  if (poses.cols() != kPoseDim) throw std::runtime_error(motion_path + ": pose vectors are not 168 wide");
  if (o.format == Format::kBvh) check_upright(poses, motion_path);
  s.start_pose.resize(kPoseDim);
  for (int c = 0; c < kPoseDim; ++c) s.start_pose[c] = poses(0, c);
  for (int key : keys)
    for (int c = 0; c < kPoseDim; ++c) s.key_poses.push_back(poses(key, c));

  const motion::CurveFit fit = motion::fit_curves(poses, dance.fps, keys, o.fit);
  if (fit.intervals.size() != keys.size() - 1 || fit.parameters() != kPoseDim)
    throw std::runtime_error(motion_path + ": curve fit returned an unexpected shape");
  // Parameter p = joint·7 + channel, 8 numbers each: p·8 + k = joint·56 + channel·8 + k.
  for (const auto& interval : fit.intervals)
    for (const auto& curve : interval.curves)
      for (float v : curve.params()) s.curves.push_back(v);

  const audio::Matrix bf = audio::beat_features(music.frames, s.beats);
  const audio::Matrix itv = audio::interval_features(music.frames, s.beats, o.subwindows);
  s.beat_features.assign(bf.data(), bf.data() + bf.size());
  s.interval_features.assign(itv.data(), itv.data() + itv.size());

  for (const auto* v : {&s.beat_features, &s.key_poses, &s.interval_features, &s.curves})
    for (float x : *v)
      if (!std::isfinite(x)) throw std::runtime_error(music_path + ": non-finite feature or pose values");

  return s;
}

}  // namespace dancenet::data
