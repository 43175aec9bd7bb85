// Beats, then bars, of a song (rhythm.hpp).
#include "dancenet/audio/rhythm.hpp"

#include "dancenet/audio/beats_file.hpp"

namespace dancenet::audio {

Rhythm track_rhythm(const Analysis& song, const RhythmOptions& opt) {
  Rhythm r;
  if (opt.beats) {
    r.beats = beat_track_from_times(*opt.beats, song.duration(), opt.beats_name);
  } else {
    BeatOptions tracking;
    tracking.bpm = opt.bpm;
    r.beats = track_beats(song, tracking);
  }
  BarOptions bars;
  if (opt.bar_model) bars.model = &*opt.bar_model;
  r.bars = track_bars(song, r.beats.beats, bars);
  return r;
}

}  // namespace dancenet::audio
