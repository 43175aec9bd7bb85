// The per-style instrument palettes of the synthetic songs and the per-song draw from them.
// This table is the one place that says which General MIDI sounds suit which style.
#include "dancenet/synth/instruments.hpp"

#include <filesystem>
#include <stdexcept>

namespace dancenet::synth {
namespace {

// Indexed like kAllStyles. Programs: 4/5 electric pianos, 29/30 overdriven/distortion
// guitar, 32 acoustic bass, 33 fingered, 34 picked, 35 fretless, 38/39 synth basses,
// 11 vibraphone, 40 violin, 48 strings, 56 trumpet, 58 tuba, 61 brass section, 68 oboe,
// 73 flute, 80/81 square/saw leads, 88-95 the synth pads.
const InstrumentPalette kPalettes[kStyleCount] = {
    /* house   */ {{38, 39}, {88, 89, 90, 91, 92, 93, 94, 95}, {81}, {kElectronicKit, kTr808Kit}},
    /* hiphop  */ {{33, 38}, {4, 5}, {11, 80}, {kTr808Kit}},
    /* poprock */ {{34}, {29, 30}, {29, 30}, {kStandardKit, kPowerKit}},
    /* waltz   */ {{32, 58}, {0, 48}, {73, 40}, {kStandardKit, kJazzKit}},
    /* latin   */ {{35, 32}, {0}, {56, 61}, {kStandardKit}},
    /* ballad  */ {{32}, {0, 48, 89}, {73, 68}, {kBrushKit}},
};

int pick(const std::vector<int>& options, SynthRng& rng) { return options[rng.below(int(options.size()))]; }

}  // namespace

InstrumentMix parse_instrument_mix(const std::string& name) {
  for (InstrumentMix m : {InstrumentMix::GeneralMidi, InstrumentMix::Oscillators, InstrumentMix::Mixed})
    if (name == instrument_mix_name(m)) return m;
  throw std::runtime_error("unknown instruments '" + name + "' (expected gm, oscillators or mixed)");
}

const char* instrument_mix_name(InstrumentMix mix) {
  switch (mix) {
    case InstrumentMix::GeneralMidi: return "gm";
    case InstrumentMix::Oscillators: return "oscillators";
    case InstrumentMix::Mixed: return "mixed";
  }
  throw std::runtime_error("unknown instrument mix value");
}

const InstrumentPalette& instrument_palette(Style style) { return kPalettes[static_cast<int>(style)]; }

Instruments draw_instruments(Style style, SynthRng& rng, InstrumentMix mix) {
  Instruments ins;
  if (mix == InstrumentMix::Oscillators || (mix == InstrumentMix::Mixed && rng.chance(0.2))) return ins;
  const InstrumentPalette& p = instrument_palette(style);
  ins.kind = InstrumentKind::GeneralMidi;
  ins.bass_program = pick(p.bass, rng);
  ins.chord_program = pick(p.chords, rng);
  ins.lead_program = pick(p.lead, rng);
  ins.drum_kit = pick(p.kits, rng);
  return ins;
}

nlohmann::json instruments_json(const Instruments& ins) {
  if (ins.kind == InstrumentKind::Oscillators) return {{"kind", "oscillators"}};
  return {{"kind", "gm"}, {"bass_program", ins.bass_program}, {"chord_program", ins.chord_program},
          {"lead_program", ins.lead_program}, {"drum_kit", ins.drum_kit}};
}

std::string default_soundfont() {
  for (const char* path : {"/usr/share/sounds/sf2/TimGM6mb.sf2", "/usr/share/sounds/sf2/FluidR3_GM.sf2"})
    if (std::filesystem::is_regular_file(path)) return path;
  throw std::runtime_error(
      "no General MIDI soundfont in /usr/share/sounds/sf2 (install the Debian package timgm6mb-soundfont)");
}

}  // namespace dancenet::synth
