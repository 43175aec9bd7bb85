// Finding the music–dance pairs of a dataset folder, per format (layouts in docs/data.md):
//   phantomdance  motion JSON + audio with the same stem, anywhere under the root
//   aistpp        motions/*.pkl; the music is named by the sequence name's fifth field
//                 (gBR_sBM_cAll_d04_mBR0_ch01 → mBR0.wav), anywhere under the root
//   bvh           .bvh + audio with the same stem, anywhere under the root
//   synth         the `dancenet synth` folder: index.json lists music, motion and true beats;
//                 several items (dances) may share one music file, ids must be unique
// Audio is any of .wav .flac .ogg .mp3 (lower or upper case).
#pragma once

#include <string>
#include <vector>

namespace dancenet::data {

enum class Format { kPhantomDance, kAistpp, kBvh, kSynth };
Format parse_format(const std::string& name);  // throws on an unknown name
const char* format_name(Format format);

struct PairSource {
  std::string name;        // unique pair name (the motion's stem; synth: the item's id)
  std::string music;       // paths relative to the root
  std::string motion;
  std::string true_beats;  // synth: beats/<id>.json; "" otherwise
  std::string style;       // synth: the song's style; "" otherwise
};

// A file that could not be paired, and why (reported and counted by prepare).
struct Unpaired {
  std::string file, reason;
};

struct Discovery {
  std::vector<PairSource> pairs;  // sorted by name
  std::vector<Unpaired> unpaired;
};

// Throws std::runtime_error when `root` is not a folder or (synth) index.json is unreadable.
Discovery discover_pairs(Format format, const std::string& root);

// The AIST++ music id of a sequence name: its fifth '_'-separated field ("" if absent).
std::string aistpp_music_id(const std::string& sequence_name);

}  // namespace dancenet::data
