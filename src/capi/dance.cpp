// Reading a dance: its sizes, its skeleton and views of its frames, beats, key poses and bars.
#include "boundary.hpp"
#include "handles.hpp"

using dancenet::capi::boundary;
using dancenet::capi::Failure;
using dancenet::capi::require;
using dancenet::capi::view;

extern "C" {

dancenet_status dancenet_dance_get_info(const dancenet_dance* dance, dancenet_dance_info* info) {
  return boundary([&] {
    require(dance, "dance");
    require(info, "info");
    const dancenet::motion::Motion& m = dance->dance.motion;
    info->frames = m.frames();
    info->fps = int(m.fps);
    info->joints = m.skeleton.joints();
    info->beats = int(m.beats.size());
    info->tempo_bpm = dance->dance.tempo_bpm;
  });
}

dancenet_status dancenet_dance_beat_confidence(const dancenet_dance* dance, double* confidence) {
  return boundary([&] {
    require(dance, "dance");
    require(confidence, "confidence");
    *confidence = dance->beat_confidence;
  });
}

dancenet_status dancenet_dance_joint(const dancenet_dance* dance, int joint, const char** name, int* parent,
                                     float offset[3]) {
  return boundary([&] {
    require(dance, "dance");
    require(name, "name");
    const dancenet::motion::Skeleton& s = dance->dance.motion.skeleton;
    if (joint < 0 || joint >= s.joints())
      throw Failure(DANCENET_ERROR_ARGUMENT, "joint " + std::to_string(joint) + " is outside 0.." + std::to_string(s.joints() - 1));
    *name = s.names[joint].c_str();
    if (parent) *parent = s.parents[joint];
    if (offset)
      for (int a = 0; a < 3; ++a) offset[a] = s.offsets[joint][a];
  });
}

dancenet_status dancenet_dance_root_positions(const dancenet_dance* dance, const float** data, size_t* count) {
  return view(dance, "dance", data, count, [](const dancenet_dance& d) -> const std::vector<float>& { return d.roots; });
}

dancenet_status dancenet_dance_rotations(const dancenet_dance* dance, const float** data, size_t* count) {
  return view(dance, "dance", data, count, [](const dancenet_dance& d) -> const std::vector<float>& { return d.rotations; });
}

dancenet_status dancenet_dance_key_poses(const dancenet_dance* dance, const float** data, size_t* count) {
  return view(dance, "dance", data, count, [](const dancenet_dance& d) -> const std::vector<float>& { return d.key_poses; });
}

dancenet_status dancenet_dance_beat_times(const dancenet_dance* dance, const double** data, size_t* count) {
  return view(dance, "dance", data, count, [](const dancenet_dance& d) -> const std::vector<double>& { return d.dance.motion.beats; });
}

dancenet_status dancenet_dance_downbeats(const dancenet_dance* dance, const double** data, size_t* count) {
  return view(dance, "dance", data, count, [](const dancenet_dance& d) -> const std::vector<double>& { return d.dance.bars.downbeats; });
}

dancenet_status dancenet_dance_phrase_starts(const dancenet_dance* dance, const double** data, size_t* count) {
  return view(dance, "dance", data, count,
              [](const dancenet_dance& d) -> const std::vector<double>& { return d.dance.bars.phrase_starts; });
}

}  // extern "C"
