// The C API tests' shared fixtures: a short synthetic song (6 s at 120 BPM, written once per
// test program) and the default model opened through the C API.
#pragma once

#include "dancenet/audio/io.hpp"
#include "dancenet/dancenet.h"
#include "dancenet/synth/groove_song.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dancenet::test {

// The song's path: a WAV at 22050 Hz, mono, in a folder of this process's own, removed when
// the test program exits.
inline const std::string& capi_song() {
  struct Song {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dancenet_capi_song_" + std::to_string(::getpid()));
    std::string path = (dir / "song.wav").string();
    Song() {
      std::filesystem::create_directories(dir);
      synth::SongSpec spec;
      spec.seconds = 6;
      spec.leading_silence = 0.3;
      const synth::GrooveSong s = synth::make_song(spec);
      audio::write_audio(path, s.samples, s.sample_rate);
    }
    ~Song() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  };
  static const Song song;
  return song.path;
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
