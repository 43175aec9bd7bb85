// A cache's song as ground-truth and generated dances (see cache_song.hpp).
#include "dancenet/generate/cache_song.hpp"

#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/skeleton.hpp"

namespace dancenet::generate {

std::vector<double> song_beats(const data::SongView& s) { return {s.beat_times, s.beat_times + s.beats}; }

audio::Matrix song_beat_features(const data::SongView& s) {
  return Eigen::Map<const audio::Matrix>(s.beat_features, s.beats, data::kFeatureDim);
}

audio::Matrix song_interval_features(const data::Cache& cache, const data::SongView& s) {
  return Eigen::Map<const audio::Matrix>(s.interval_features, s.intervals, cache.interval_dim());
}

motion::Motion ground_truth_dance(const data::SongView& s) {
  const std::vector<double> beats = song_beats(s);
  motion::Motion m = motion::curves_to_motion(curves_from_layout(s.key_poses, s.curves, beats, beats.back()),
                                              motion::smpl_skeleton(), s.fps);
  m.beats = beats;
  return m;
}

Dance generate_song_dance(const DanceModel& model, const data::Cache& cache, const data::SongView& s,
                          DanceOptions options) {
  const std::vector<double> beats = song_beats(s);
  options.fps = s.fps;
  return generate_dance(model, song_beat_features(s), song_interval_features(cache, s), beats, beats.back(), options);
}

}  // namespace dancenet::generate
