/* dance_c SONG SEED OUT.json: the dance of SONG for SEED with the default model, exported to
 * memory as JSON and written to OUT.json, through an installed libdancenet found by
 * pkg-config (tests/capi/install_test.cpp compiles it as C99 with -Wall -Werror). */
#include <dancenet/dancenet.h>

#include <stdio.h>
#include <stdlib.h>

static int fail(const char* what) {
  fprintf(stderr, "dance_c: %s: %s\n", what, dancenet_last_error());
  return 1;
}

int main(int argc, char** argv) {
  dancenet_model* model = NULL;
  dancenet_dance* dance = NULL;
  dancenet_options options;
  void* json = NULL;
  size_t size = 0;
  FILE* out;
  if (argc != 4) {
    fprintf(stderr, "usage: dance_c SONG SEED OUT.json\n");
    return 2;
  }
  dancenet_options_init(&options);
  options.seed = strtoull(argv[2], NULL, 10);
  if (dancenet_model_open(NULL, &model) != DANCENET_OK) return fail("model");
  if (dancenet_generate_file(model, argv[1], &options, &dance) != DANCENET_OK) return fail(argv[1]);
  if (dancenet_export_memory(dance, "json", DANCENET_SAMPLING_LINEAR, &json, &size) != DANCENET_OK) return fail("export");
  out = fopen(argv[3], "wb");
  if (!out || fwrite(json, 1, size, out) != size || fclose(out) != 0) {
    fprintf(stderr, "dance_c: cannot write %s\n", argv[3]);
    return 1;
  }
  printf("dancenet %s: %zu bytes of JSON\n", dancenet_version(), size);
  dancenet_free(json);
  dancenet_dance_free(dance);
  dancenet_model_free(model);
  return 0;
}
