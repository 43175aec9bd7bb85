// Which instruments play a synthetic song: the built-in oscillators (synth/music.hpp's
// render_song) or General MIDI programs and a drum kit played from a soundfont
// (synth/gm_render.hpp's render_song_gm). A model trained only on oscillator timbres does
// not carry over to recorded music, so songs of one style draw their bass, chord and lead
// sounds and their drum kit from the programs a musician would pick for that style.
//
// The programs are General MIDI numbers counted from 0 (0 Acoustic Grand Piano,
// 38 Synth Bass 1, 81 Lead 2 (sawtooth), ...); drum kits are presets of bank 128.
#pragma once

#include "dancenet/synth/random.hpp"
#include "dancenet/synth/style.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dancenet::synth {

enum class InstrumentKind { Oscillators, GeneralMidi };

// General MIDI drum kits (bank 128 presets). A soundfont that lacks the chosen kit is
// played with kStandardKit (gm_render.hpp).
inline constexpr int kStandardKit = 0, kRoomKit = 8, kPowerKit = 16, kElectronicKit = 24,
                     kTr808Kit = 25, kJazzKit = 32, kBrushKit = 40;

struct Instruments {
  InstrumentKind kind = InstrumentKind::Oscillators;
  // General MIDI only (ignored for Oscillators): programs 0..127 of bank 0 and the kit.
  int bass_program = 0;
  int chord_program = 0;
  int lead_program = 0;
  int drum_kit = kStandardKit;

  bool operator==(const Instruments&) const = default;
};

// How a dataset chooses instruments per song: every song General MIDI ("gm"), every song
// the oscillators ("oscillators": the renderer and its bytes as before), or "mixed"
// (1 song in 5 oscillators, the rest General MIDI, drawn per song).
enum class InstrumentMix { GeneralMidi, Oscillators, Mixed };

// "gm", "oscillators" or "mixed"; throws std::runtime_error naming the text when unknown.
InstrumentMix parse_instrument_mix(const std::string& name);
const char* instrument_mix_name(InstrumentMix mix);

// The programs a style draws from, each choice equally likely.
struct InstrumentPalette {
  std::vector<int> bass, chords, lead, kits;
};
const InstrumentPalette& instrument_palette(Style style);

// One song's instruments. Oscillators draws nothing from `rng` (so a dataset made with
// it is unchanged); GeneralMidi draws bass, chords, lead and kit from the style's
// palette; Mixed first draws oscillators with probability 1/5, else as GeneralMidi.
Instruments draw_instruments(Style style, SynthRng& rng, InstrumentMix mix = InstrumentMix::Mixed);

// For beats/<id>.json: {"kind": "oscillators"} or {"kind": "gm", "bass_program": 38,
// "chord_program": 89, "lead_program": 81, "drum_kit": 25}.
nlohmann::json instruments_json(const Instruments& instruments);

// The General MIDI soundfont to use when none is given: the first that exists of
// /usr/share/sounds/sf2/TimGM6mb.sf2 (Debian timgm6mb-soundfont, 6 MB) and
// /usr/share/sounds/sf2/FluidR3_GM.sf2 (fluid-soundfont-gm). Throws std::runtime_error
// naming the package to install when neither does.
std::string default_soundfont();

}  // namespace dancenet::synth
