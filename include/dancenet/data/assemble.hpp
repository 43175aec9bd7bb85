// Turning prepared songs into the final cache contents: the by-song split, the windows
// and the normalisation statistics over the training split.
#pragma once

#include "dancenet/data/cache.hpp"

namespace dancenet::data {

// Songs are sorted by name first, so the cache does not depend on the order files were
// found or finished in. The split (split_by_song) is by music file: pairs with the same
// `music` are one song and land in the same split. Statistics come from training songs
// only (test songs must not leak into the standardisation).
CacheContents assemble_cache(std::vector<SongData> songs, const WindowSpec& spec, double test_fraction,
                             int subwindows = 4);

}  // namespace dancenet::data
