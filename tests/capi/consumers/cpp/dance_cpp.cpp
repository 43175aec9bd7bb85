// dance_cpp SONG SEED OUT: the dance of SONG for SEED with the default model, written to OUT
// (any export format) through an installed libdancenet: the README's C++ example.
#include <dancenet/dancenet.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

int main(int argc, char** argv) {
  if (argc != 4) return std::fprintf(stderr, "usage: dance_cpp SONG SEED OUT\n"), 2;
  dancenet_model* model = nullptr;
  dancenet_dance* dance = nullptr;
  dancenet_options options;
  dancenet_options_init(&options);
  options.seed = std::strtoull(argv[2], nullptr, 10);
  if (dancenet_model_open(nullptr, &model) != DANCENET_OK ||
      dancenet_generate_file(model, argv[1], &options, &dance) != DANCENET_OK ||
      dancenet_export_file(dance, argv[3], DANCENET_SAMPLING_LINEAR) != DANCENET_OK) {
    std::fprintf(stderr, "dance_cpp: %s\n", dancenet_last_error());
    return 1;
  }
  dancenet_dance_info info;
  dancenet_dance_get_info(dance, &info);
  std::printf("%d frames, %d beats\n", info.frames, info.beats);
  dancenet_dance_free(dance);
  dancenet_model_free(model);
  return 0;
}
