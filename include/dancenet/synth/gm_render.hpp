// Rendering a synthetic song's score with real (sampled) instruments: the notes of
// synth/music.hpp played through General MIDI programs of a soundfont by libfluidsynth,
// offline, so that songs sound like recorded music rather than like oscillators.
#pragma once

#include "dancenet/synth/instruments.hpp"
#include "dancenet/synth/music.hpp"
#include "dancenet/synth/score.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

// Renders `notes` to `plan.duration_s` seconds of mono audio in [-1, 1] at `sample_rate`
// (8000..96000 Hz), peak at 0.89 (−1 dBFS), with a 5 ms fade-in and a 0.5 s fade-out like
// render_song.
//
// Parts and MIDI channels: Bass on channel 1, Chord on 2, Lead on 3, each with its program
// from `instruments` (bank 0); drums on channel 10 with the kit (bank 128; a kit the
// soundfont lacks falls back to the standard kit 0). Drum keys: Kick 36, Snare 38, Clap 39,
// HatClosed 42, HatOpen 46, Crash 49, Rim 37, Shaker 70; Conga by the note's pitch (≥ 58:
// low 64, open high 63, muted high 62 as the pitch rises; below 58 they are the pop/rock
// fill toms and play the nearest GM tom, 41..50). Velocity round(1 + 126·velocity);
// pitched notes end after `length_s` (at least 20 ms), drums after 0.5 s. Reverb and chorus
// are on at modest levels (drums and bass nearly dry).
//
// Timing: fluidsynth starts and stops voices only at its 64-sample block boundaries, so
// every event is moved to the nearest boundary: within ±32 samples of the score (±1.45 ms
// at 22050 Hz, below the score's own 2 ms kick humanisation).
//
// Deterministic: the same arguments give bit-identical output (one synthesiser per call,
// no threads or audio driver). Safe to call from several threads at once. The soundfont is
// loaded on every call (TimGM6mb: ≈ 50 ms).
//
// Throws std::runtime_error when `instruments.kind` is not GeneralMidi, a program is
// outside 0..127 or missing from the soundfont, the rate is out of range, or the soundfont
// is missing, not a SoundFont 2 file, truncated or otherwise rejected by fluidsynth (the
// message names the file).
std::vector<float> render_song_gm(const SongPlan& plan, const std::vector<Note>& notes, int sample_rate,
                                  const Instruments& instruments, const std::string& soundfont);

}  // namespace dancenet::synth
