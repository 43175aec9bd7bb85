/* dancenet's C API: music in, a 3D dance out, for programs that call native code through a C
 * ABI (C, C++, Unity's P/Invoke, Unreal, Godot, Python's ctypes). It is libdancenet's whole
 * interface: the shared library exports these functions and nothing else.
 *
 * C99, no C++ types. Objects are opaque handles made by dancenet_model_open,
 * dancenet_generate_* and dancenet_rhythm_file / _pcm and released by the matching
 * dancenet_*_free (a null handle is a no-op). Arrays the library hands out are either
 * read-only views into a handle (valid until the handle is freed) or, where the call says
 * so, blocks to release with dancenet_free.
 *
 * Errors: every call except the free functions, dancenet_version and dancenet_last_error
 * returns a dancenet_status. On failure an output handle or block is set to NULL (when the
 * pointer to it is not itself NULL), other outputs are left as they were, and
 * dancenet_last_error() holds a one-line message naming the input and the problem,
 * the same message the command line prints. No C++ exception, abort or exit crosses this
 * boundary; an out-of-memory condition is DANCENET_ERROR_MEMORY.
 *
 * Thread safety: every function may be called from any thread. A dancenet_model is
 * read-only once open: several threads may generate with one model at once. A dancenet_dance
 * or dancenet_rhythm is read-only once made: any number of threads may read it (and export
 * the dance) at once. Freeing a
 * handle while another thread uses it is the caller's race. The error message is per thread.
 *
 * Conventions (docs/design.md): right-handed, +Y up, metres, seconds; quaternions x, y, z, w;
 * the SMPL skeleton of 24 joints, a parent before its children.
 */
#ifndef DANCENET_DANCENET_H
#define DANCENET_DANCENET_H

#include <stddef.h>
#include <stdint.h>

#if defined(DANCENET_BUILDING_LIBRARY)
#define DANCENET_API __attribute__((visibility("default")))
#else
#define DANCENET_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dancenet_status {
  DANCENET_OK = 0,
  DANCENET_ERROR_ARGUMENT = 1, /* a null pointer, a size or option out of range, a NaN sample */
  DANCENET_ERROR_IO = 2,       /* a file that is missing, unreadable, corrupt, or cannot be written */
  DANCENET_ERROR_FAILED = 3,   /* valid input the library cannot make a dance of (no beats, ...) */
  DANCENET_ERROR_MEMORY = 4    /* out of memory */
} dancenet_status;

/* The library's version, "MAJOR.MINOR.PATCH" (static storage). */
DANCENET_API const char* dancenet_version(void);

/* The message of the last failed call on this thread ("" when none failed yet). Valid until
 * the next dancenet call on this thread. */
DANCENET_API const char* dancenet_last_error(void);

/* Releases a block the library allocated for the caller (dancenet_export_memory, dancenet_beats,
 * dancenet_features, dancenet_load_audio). NULL is a no-op. */
DANCENET_API void dancenet_free(void* block);

/* ---- models ------------------------------------------------------------------------- */

typedef struct dancenet_model dancenet_model;

/* Opens a checkpoint (`dancenet train`'s model.safetensors) with both stages; `path` NULL or
 * "" opens the default model shipped with the library (share/dancenet/data). */
DANCENET_API dancenet_status dancenet_model_open(const char* path, dancenet_model** model);
DANCENET_API void dancenet_model_free(dancenet_model* model);

/* ---- generation --------------------------------------------------------------------- */

typedef struct dancenet_options {
  uint64_t seed;   /* different seeds, different dances; 0: the rest start pose */
  int fps;         /* output frame rate, 30 or 60 */
  float variation; /* spread of the key-pose sampling, 0..3 (0: the model's mean dance) */
  int knot_slopes; /* nonzero: curve slopes through the predicted knots; 0: as predicted */
  int plant_feet;  /* nonzero: feet held by leg IK where they bear weight; 0: as generated */
  /* The beats, for songs the tracker gets wrong (`dancenet generate --tempo` / `--beats`): */
  double tempo_bpm;     /* 30..400: the beats are tracked at this tempo; 0: the tracker estimates it */
  const double* beats;  /* not NULL: the dance's beats are these `beat_count` times in seconds
                           (increasing, at least 2, none past the song's end; tempo_bpm then 0);
                           read during the call only */
  size_t beat_count;
  /* The bar model file the dance's bars and 8-count phrases are found by (`dancenet generate
   * --bar-model`, `dancenet fit-bars --model`; NULL or "": the shipped model): read during the
   * call (a missing or bad file is DANCENET_ERROR_IO, naming it) and kept with the dance, whose
   * .json and web player page mark those bars. */
  const char* bar_model;
} dancenet_options;

/* The defaults of `dancenet generate`: seed 0, 30 fps, variation 0.25, knot slopes, planted
 * feet, tracked beats (tempo_bpm 0, beats NULL), the shipped bar model (bar_model NULL). */
DANCENET_API dancenet_status dancenet_options_init(dancenet_options* options);

typedef struct dancenet_dance dancenet_dance;

/* A dance for a music file (WAV, FLAC, OGG, MP3; any rate and channel count). `options` NULL:
 * the defaults. The same song, model and options give the dance `dancenet generate` writes. */
DANCENET_API dancenet_status dancenet_generate_file(const dancenet_model* model, const char* music_path,
                                                    const dancenet_options* options, dancenet_dance** dance);

/* A dance for PCM samples: `frames` frames of `channels` interleaved floats (1: mono,
 * 2: stereo L R L R ...) at `sample_rate` Hz (any rate in (0, 768000]), nominally in [-1, 1]. */
DANCENET_API dancenet_status dancenet_generate_pcm(const dancenet_model* model, const float* samples, size_t frames,
                                                   int channels, double sample_rate, const dancenet_options* options,
                                                   dancenet_dance** dance);
DANCENET_API void dancenet_dance_free(dancenet_dance* dance);

/* ---- reading a dance ---------------------------------------------------------------- */

typedef struct dancenet_dance_info {
  int frames;       /* T: frame k is at k / fps seconds of the song */
  int fps;
  int joints;       /* J (24) */
  int beats;        /* L: beat times and key poses */
  double tempo_bpm; /* the song's tempo */
} dancenet_dance_info;

DANCENET_API dancenet_status dancenet_dance_get_info(const dancenet_dance* dance, dancenet_dance_info* info);

/* How sure the beat tracker was of the dance's beats, 0..1 (tempo clarity times steadiness
 * times its certainty of the phase; docs/audio.md, "Confidence"). Below
 * DANCENET_LOW_BEAT_CONFIDENCE the beats may be at the wrong tempo or on the off-beat, and
 * the dance with them: the command line warns there, and
 * its --tempo / --beats options override the tracker. The library itself prints nothing. */
#define DANCENET_LOW_BEAT_CONFIDENCE 0.5
DANCENET_API dancenet_status dancenet_dance_beat_confidence(const dancenet_dance* dance, double* confidence);

/* The skeleton: joint `joint`'s name (static to the dance), its parent (-1 for the root) and its
 * rest offset from the parent (3 floats). `parent` or `offset` may be NULL. */
DANCENET_API dancenet_status dancenet_dance_joint(const dancenet_dance* dance, int joint, const char** name,
                                                  int* parent, float offset[3]);

/* Views into the dance (valid until dancenet_dance_free), each with its number of floats:
 *   root positions  T × 3: the root joint's world position per frame
 *   rotations       T × J × 4: each joint's rotation relative to its parent (x, y, z, w)
 *   beat times      L: seconds
 *   key poses       L × J × 7: the pose at each beat, docs/design.md's pose vector: per joint a
 *                   position x, y, z (the root's in the world; the others' relative to the
 *                   root's, the model's own prediction, which the post-processing of the
 *                   feet and root does not revise) then its parent-relative rotation x, y, z, w */
DANCENET_API dancenet_status dancenet_dance_root_positions(const dancenet_dance* dance, const float** data, size_t* count);
DANCENET_API dancenet_status dancenet_dance_rotations(const dancenet_dance* dance, const float** data, size_t* count);
DANCENET_API dancenet_status dancenet_dance_beat_times(const dancenet_dance* dance, const double** data, size_t* count);
DANCENET_API dancenet_status dancenet_dance_key_poses(const dancenet_dance* dance, const float** data, size_t* count);

/* The song's bars at the dance's beats, by options.bar_model (doubles, seconds; as its .json's
 * "bars" and "phrases"): the downbeats, and the starts of its phrases of two bars (the 8 counts
 * of 4/4). Both are empty when the song has too few beats for two bars. */
DANCENET_API dancenet_status dancenet_dance_downbeats(const dancenet_dance* dance, const double** data, size_t* count);
DANCENET_API dancenet_status dancenet_dance_phrase_starts(const dancenet_dance* dance, const double** data, size_t* count);

/* ---- export ------------------------------------------------------------------------- */

typedef enum dancenet_sampling {
  DANCENET_SAMPLING_LINEAR = 0, /* glTF: one LINEAR key per frame (what Blender and assimp read exactly) */
  DANCENET_SAMPLING_CURVES = 1  /* glTF: CUBICSPLINE keys carrying the Hermite curves; FBX: cubic keys (.glb/.gltf/.fbx only) */
} dancenet_sampling;

/* `sampling` is a dancenet_sampling value, passed as an int so that any value a caller sends
 * (an out-of-range one is an argument error) is well defined on both sides of the ABI. */

/* Writes the dance to `path` in the format its extension names (.glb, .gltf, .fbx, .bvh, .json, .png,
 * .html: the web player, and .mp4: a 1280x720 video with the song's sound, both for a dance
 * generated from a music file; .gif: a 4 s silent loop), atomically (nothing half-written on
 * failure); byte for byte what `dancenet generate` writes (with `--bar-model` where the dance's
 * options.bar_model named one). Video needs a build with FFmpeg. */
DANCENET_API dancenet_status dancenet_export_file(const dancenet_dance* dance, const char* path,
                                                  int sampling);

/* A video of the dance, as `dancenet generate --out X.mp4|.gif --size WxH --seconds S` writes
 * it: `music_path` the song whose sound the .mp4 carries (NULL: the file the dance was
 * generated from; a dance from PCM has none, so its .mp4 needs one), `width` x `height`
 * pixels (even, 64..3840 x 64..2160, a .gif at most 1280x720; 0 x 0: 1280x720), `seconds`
 * > 0: only the first seconds (0: an .mp4 the whole song, a .gif 4 s). */
DANCENET_API dancenet_status dancenet_export_video(const dancenet_dance* dance, const char* path, const char* music_path,
                                                   int width, int height, double seconds);

/* The web player page (.html) of a dance generated from a music file, as `dancenet generate
 * --out X.html --bar-model FILE` writes it: its timeline's bars found by the bar model file
 * `bar_model_path` (`dancenet fit-bars --model`; NULL or "": the dance's own, options.bar_model,
 * as dancenet_export_file). A path not ending in .html or a dance from PCM (no song to embed) is
 * DANCENET_ERROR_ARGUMENT; a missing or bad bar model file DANCENET_ERROR_IO, naming it. */
DANCENET_API dancenet_status dancenet_export_player(const dancenet_dance* dance, const char* path,
                                                    const char* bar_model_path);

/* The same file's bytes in memory: `format` is an extension ("glb", ".json", ...; .gltf, two
 * files, is not offered). *data is a block to release with dancenet_free. */
DANCENET_API dancenet_status dancenet_export_memory(const dancenet_dance* dance, const char* format,
                                                    int sampling, void** data, size_t* size);

/* ---- audio: decoding a file, analysing a buffer (PCM as for dancenet_generate_pcm) ------ */

/* Decodes a music file (WAV, FLAC, OGG, MP3), mixes it to mono and resamples it to
 * `sample_rate` Hz (8000..192000; 0: 22050, the analysis rate): *samples is a block of *count
 * floats to release with dancenet_free. */
DANCENET_API dancenet_status dancenet_load_audio(const char* path, int sample_rate, float** samples, size_t* count);

/* Beat times in seconds: *times is a block of *count doubles to release with dancenet_free.
 * (dancenet_rhythm_pcm gives the same beats with their bars, tempo and confidence.) */
DANCENET_API dancenet_status dancenet_beats(const float* samples, size_t frames, int channels, double sample_rate,
                                            double** times, size_t* count);

/* ---- rhythm: a song's beats, bars and 8-count phrases (`dancenet beats --json`) -------- */

typedef struct dancenet_rhythm_options {
  double tempo_bpm;      /* 30..400: the beats are tracked at this tempo; 0: the tracker estimates it */
  const double* beats;   /* not NULL: the bars of these `beat_count` times in seconds (increasing,
                            at least 2, none past the song's end; tempo_bpm then 0) instead of
                            tracked beats; read during the call only */
  size_t beat_count;
  const char* bar_model; /* the bar model file to find the bars with (`dancenet fit-bars
                            --model`, docs/audio.md); NULL or "": the model shipped with the library */
} dancenet_rhythm_options;

/* The defaults of `dancenet beats`: tracked beats, the shipped bar model (all zero). */
DANCENET_API dancenet_status dancenet_rhythm_options_init(dancenet_rhythm_options* options);

typedef struct dancenet_rhythm dancenet_rhythm;

/* The beats, bars and phrases of a music file (as for dancenet_generate_file) or of PCM
 * samples (as for dancenet_generate_pcm); `options` NULL: the defaults. Music without a pulse
 * is no failure: its rhythm has no beats (and no bars). The same numbers `dancenet beats --json`
 * prints for the same song and options. */
DANCENET_API dancenet_status dancenet_rhythm_file(const char* music_path, const dancenet_rhythm_options* options,
                                                  dancenet_rhythm** rhythm);
DANCENET_API dancenet_status dancenet_rhythm_pcm(const float* samples, size_t frames, int channels, double sample_rate,
                                                 const dancenet_rhythm_options* options, dancenet_rhythm** rhythm);
DANCENET_API void dancenet_rhythm_free(dancenet_rhythm* rhythm);

typedef struct dancenet_rhythm_info {
  size_t beats;          /* N: the beat times; beat_in_bar and beat_in_phrase have N too, or 0 without bars */
  double tempo_bpm;      /* the song's tempo; 0 without beats */
  double confidence;     /* the beat tracker's, 0..1 (DANCENET_LOW_BEAT_CONFIDENCE); 1 for a given tempo or beats */
  int beats_per_bar;     /* m, the meter; 0: too few beats for two bars */
  double bar_confidence; /* the chosen bars' probability among every meter and phase, 0..1 */
} dancenet_rhythm_info;

DANCENET_API dancenet_status dancenet_rhythm_get_info(const dancenet_rhythm* rhythm, dancenet_rhythm_info* info);

/* Views into the rhythm (valid until dancenet_rhythm_free), each with its number of values:
 *   beat times      N: seconds
 *   beat_in_bar     N: each beat's position in its bar, 0 at a downbeat .. m - 1 (beats before
 *                   the first downbeat count up to it)
 *   beat_in_phrase  N: the same in its 8-count phrase (2 bars), 0 .. 2m - 1
 *   downbeats       seconds: the beats at position 0 of their bar
 *   phrase starts   seconds: the beats at position 0 of their phrase */
DANCENET_API dancenet_status dancenet_rhythm_beat_times(const dancenet_rhythm* rhythm, const double** data, size_t* count);
DANCENET_API dancenet_status dancenet_rhythm_beat_in_bar(const dancenet_rhythm* rhythm, const int** data, size_t* count);
DANCENET_API dancenet_status dancenet_rhythm_beat_in_phrase(const dancenet_rhythm* rhythm, const int** data, size_t* count);
DANCENET_API dancenet_status dancenet_rhythm_downbeats(const dancenet_rhythm* rhythm, const double** data, size_t* count);
DANCENET_API dancenet_status dancenet_rhythm_phrase_starts(const dancenet_rhythm* rhythm, const double** data, size_t* count);

/* Frame features (`dancenet features`' frame_features): *rows frames (frame t centred at
 * t * 512 / 22050 s) × *cols (52: 13 MFCC, 13 delta, 13 delta-delta, log energy, 12 chroma),
 * row-major, in a block to release with dancenet_free. */
DANCENET_API dancenet_status dancenet_features(const float* samples, size_t frames, int channels, double sample_rate,
                                               float** features, size_t* rows, size_t* cols);

#ifdef __cplusplus
}
#endif

#endif /* DANCENET_DANCENET_H */
