// The C API tests' shared fixtures: a short synthetic song (6 s at 120 BPM, written once per
// test program) and the default model opened through the C API.
#pragma once

#include "dancenet/audio/io.hpp"
#include "dancenet/dancenet.h"
#include "dancenet/synth/groove_song.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

namespace dancenet::test {

// The song's path: a WAV at 22050 Hz, mono, in a folder of this process's own.
inline const std::string& capi_song() {
  static const std::string path = [] {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("dancenet_capi_song_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    synth::SongSpec spec;
    spec.seconds = 6;
    spec.leading_silence = 0.3;
    const synth::GrooveSong s = synth::make_song(spec);
    const std::string p = (dir / "song.wav").string();
    audio::write_audio(p, s.samples, s.sample_rate);
    return p;
  }();
  return path;
}

// The default model, opened once (null when opening failed: the test that needs it fails).
inline const dancenet_model* capi_default_model() {
  static dancenet_model* m = [] {
    dancenet_model* opened = nullptr;
    dancenet_model_open(nullptr, &opened);
    return opened;
  }();
  return m;
}

}  // namespace dancenet::test
