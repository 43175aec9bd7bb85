// dance_cpp SONG SEED OUT CPP_OUT: the dance of SONG for SEED with the default model through
// an installed libdancenet, twice: written to OUT through the C API and to CPP_OUT (any export
// format) through the C++ API's generate_song_file, the command line's own pipeline. The
// README's C++ example; tests/capi/install_test.cpp builds it with find_package(DanceNet).
#include <dancenet/dancenet.h>
#include <dancenet/generate/song_file.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 5) return std::fprintf(stderr, "usage: dance_cpp SONG SEED OUT CPP_OUT\n"), 2;
  const unsigned long long seed = std::strtoull(argv[2], nullptr, 10);
  dancenet_model* model = nullptr;
  dancenet_dance* dance = nullptr;
  dancenet_options options;
  dancenet_options_init(&options);
  options.seed = seed;
  if (dancenet_model_open(nullptr, &model) != DANCENET_OK ||
      dancenet_generate_file(model, argv[1], &options, &dance) != DANCENET_OK ||
      dancenet_export_file(dance, argv[3], DANCENET_SAMPLING_LINEAR) != DANCENET_OK) {
    std::fprintf(stderr, "dance_cpp: %s\n", dancenet_last_error());
    return 1;
  }
  dancenet_dance_info info;
  dancenet_dance_get_info(dance, &info);
  std::printf("C API: %d frames, %d beats\n", info.frames, info.beats);
  dancenet_dance_free(dance);
  dancenet_model_free(model);

  try {  // the C++ API throws std::runtime_error with the command line's message
    dancenet::generate::SongFileOptions song;
    song.music = argv[1];
    song.out = argv[4];
    song.seed = seed;
    const dancenet::generate::SongFileSummary s = dancenet::generate::generate_song_file(song);
    std::printf("C++ API: %zu beats at %.1f BPM, %d frames\n", s.beats, s.tempo_bpm, s.frames);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dance_cpp: %s\n", e.what());
    return 1;
  }
  return 0;
}
