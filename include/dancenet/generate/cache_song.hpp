// A prepared cache's song as dances: its ground truth (the cached key poses and curves) and
// a dance generated from its cached features. `dancenet eval --model --data` and `dancenet
// train`'s validation on free-running dances (validation.hpp) both pair the two this way.
#pragma once

#include "dancenet/audio/features.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/generate/dance.hpp"
#include "dancenet/motion/motion.hpp"

#include <vector>

namespace dancenet::generate {

// The song's beat times (s), its raw per-beat features (L × 52) and raw per-interval
// features ((L−1) × S·52), copied out of the cache.
std::vector<double> song_beats(const data::SongView& song);
audio::Matrix song_beat_features(const data::SongView& song);
audio::Matrix song_interval_features(const data::Cache& cache, const data::SongView& song);

// The song's ground-truth dance: its cached key poses and curves (curves_from_layout, as
// fitted: no knot slopes, no root from the feet) at the song's frame rate, from 0 to its
// last beat; beats = the song's.
motion::Motion ground_truth_dance(const data::SongView& song);

// A dance generated for the song from its cached features (generate_dance) at the song's
// frame rate (options.fps is replaced), from 0 to its last beat, so that it pairs frame for
// frame with ground_truth_dance. Throws as generate_dance does.
Dance generate_song_dance(const DanceModel& model, const data::Cache& cache, const data::SongView& song,
                          DanceOptions options = {});

}  // namespace dancenet::generate
