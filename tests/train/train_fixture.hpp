// A small fake cache for the train tests (songs from tests/data/fake_song.hpp).
#pragma once

#include "data/fake_song.hpp"
#include "dancenet/data/assemble.hpp"

#include <string>

namespace dancenet::train::testing {

// Six songs of 5..30 beats (one shorter than a window), windows of 8 beats with hop 4.
inline std::string fake_cache(const std::string& dir) {
  std::vector<data::SongData> songs;
  const int beats[] = {20, 5, 30, 14, 24, 18};
  for (int i = 0; i < 6; ++i) songs.push_back(data::testing::fake_song(i, beats[i]));
  const std::string path = dir + "/fake.cache";
  data::write_cache(path, data::assemble_cache(songs, {8, 4}, 0.2));
  return path;
}

}  // namespace dancenet::train::testing
