// Split, windows and statistics of a prepared dataset (see assemble.hpp).
#include "dancenet/data/assemble.hpp"

#include "dancenet/data/stats.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace dancenet::data {

CacheContents assemble_cache(std::vector<SongData> songs, const WindowSpec& spec, double test_fraction,
                             int subwindows) {
  std::sort(songs.begin(), songs.end(), [](const SongData& a, const SongData& b) { return a.name < b.name; });
  for (size_t i = 1; i < songs.size(); ++i)
    if (songs[i].name == songs[i - 1].name) throw std::runtime_error("two pairs are named " + songs[i].name);
  CacheContents c;
  c.subwindows = subwindows;
  c.window_spec = spec;
  // Pairs that share a music file (several dances of one song, AIST++'s dancers) are one
  // song to the split, ranked by its first pair's name: with one dance per song the split
  // is the by-name split it always was.
  std::map<std::string, size_t> group_of_music;
  std::vector<std::string> group_names;
  std::vector<size_t> group(songs.size());
  for (size_t i = 0; i < songs.size(); ++i) {
    const auto [it, fresh] = group_of_music.try_emplace(songs[i].music.empty() ? songs[i].name : songs[i].music,
                                                        group_names.size());
    if (fresh) group_names.push_back(songs[i].name);
    group[i] = it->second;
  }
  const std::vector<bool> test_group = split_by_song(group_names, test_fraction);
  std::vector<bool> test(songs.size());
  for (size_t i = 0; i < songs.size(); ++i) test[i] = test_group[group[i]];
  StatsAccumulator beat(kFeatureDim), interval(subwindows * kFeatureDim), pose(kPoseDim), curve(kCurveDim);
  for (size_t i = 0; i < songs.size(); ++i) {
    const SongData& s = songs[i];
    const size_t L = s.beats.size();
    if (L < kMinBeats || s.beat_features.size() != L * kFeatureDim || s.key_poses.size() != L * kPoseDim ||
        s.interval_features.size() != (L - 1) * subwindows * kFeatureDim || s.curves.size() != (L - 1) * kCurveDim)
      throw std::runtime_error("song " + s.name + ": arrays do not match its " + std::to_string(L) + " beats");
    c.splits.push_back(test[i] ? Split::kTest : Split::kTrain);
    for (const Window& w : song_windows(static_cast<int32_t>(i), s.num_beats(), spec)) c.windows.push_back(w);
    if (test[i]) continue;
    beat.add(s.beat_features.data(), s.num_beats());
    pose.add(s.key_poses.data(), s.num_beats());
    interval.add(s.interval_features.data(), s.num_beats() - 1);
    curve.add(s.curves.data(), s.num_beats() - 1);
  }
  c.beat_stats = beat.finish();
  c.interval_stats = interval.finish();
  c.pose_stats = pose.finish();
  c.curve_stats = curve.finish();
  c.songs = std::move(songs);
  return c;
}

}  // namespace dancenet::data
