// A user's own beat times, for songs the tracker gets wrong (`generate --beats FILE`): the
// files `dancenet beats` writes (one time per line, or its --json object), a JSON array of
// times, or any JSON object with a "beats" array (the synthetic corpus's beats/*.json).
#pragma once

#include <string>
#include <vector>

#include "dancenet/audio/beats.hpp"

namespace dancenet::audio {

inline constexpr size_t kMaxBeatsInFile = 100000;  // 3 hours at 550 BPM

// The beat times in seconds. Text: one number per line; blank lines and lines starting with
// '#' are skipped. Throws std::runtime_error "PATH: ..." naming the problem: a missing or
// empty file, a line or entry that is not a number, a time that is negative, not finite or
// above audio's 3-hour limit, times that do not increase, fewer than 2 beats, more than
// kMaxBeatsInFile.
std::vector<double> read_beats_file(const std::string& path);

// A song's known beats and downbeats: a JSON object with "beats" and "downbeats" arrays (the
// synthetic corpus's beats/*.json, tools/midi_songs.py's files), each checked as
// read_beats_file checks beats.
struct KnownBars {
  std::vector<double> beats, downbeats;
};
KnownBars read_known_bars(const std::string& path);

// A song with known bars in a folder: its name, its music file and its truth file (for
// read_known_bars).
struct KnownSong {
  std::string name, music, truth;
};

// The songs of `folder`, which is either a `dancenet synth` dataset (index.json: each item's
// "music" and "beats" paths, in the index's order) or holds NAME.json truth files each beside
// a music file NAME.wav, .flac, .ogg or .mp3 (tools/midi_songs.py, mma_songs.py; sorted by
// name; a .json without music beside it is not a song). The truth files are not read. Throws
// std::runtime_error naming the folder (or its index): no such folder, an index that is not
// a dataset's, no songs.
std::vector<KnownSong> find_known_songs(const std::string& folder);

// Given beat times as a BeatTrack for a song of `duration_s` seconds: frames at the nearest
// analysis frame, tempo_bpm from the median interval, confidence 1. Throws "PATH: beat N (T s)
// is after the end of the song (D s)" when a beat lies past the song.
BeatTrack beat_track_from_times(const std::vector<double>& beats, double duration_s, const std::string& path);

}  // namespace dancenet::audio
