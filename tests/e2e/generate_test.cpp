// The song-to-dance pipeline end to end: generate::generate_dance on a model with random
// weights (what the pipeline does with the model's numbers, not how well it dances), and
// the `dancenet generate` command's files and errors.
#include "common/command.hpp"
#include "common/flat_bar_model.hpp"
#include "common/one_line.hpp"

#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/generate/dance.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace dancenet {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  fs::path dir, song, model;
};

// A 12 s song at 120 BPM and a tiny two-stage model with unit feature statistics.
const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.dir = fs::temp_directory_path() / ("dancenet_e2e_" + std::to_string(::getpid()));
    fs::create_directories(x.dir);
    synth::SongSpec spec;
    spec.seconds = 12;
    spec.leading_silence = 0.4;
    const synth::GrooveSong s = synth::make_song(spec);
    x.song = x.dir / "song.wav";
    audio::write_audio(x.song.string(), s.samples, s.sample_rate);
    const auto cfg = model::ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
    model::StageModel s1(cfg, 1, 1), s2(cfg, 2, 2);
    const model::FeatureStats st1{std::vector<float>(52, 0.0f), std::vector<float>(52, 1.0f)};
    const model::FeatureStats st2{std::vector<float>(208, 0.0f), std::vector<float>(208, 1.0f)};
    x.model = x.dir / "tiny.safetensors";
    model::save_checkpoint(x.model.string(), {&s1, &s2}, {{1, st1}, {2, st2}});
    return x;
  }();
  return f;
}

int run(const std::string& args) {
  const std::string cmd = std::string(DANCENET_BINARY) + " " + args + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(GenerateDance, KeyPosesSitOnTheBeatsAndTheMotionCoversTheSong) {
  const Fixture& f = fixture();
  const model::Checkpoint ckpt = model::load_checkpoint(f.model.string());
  const audio::Analysis a = audio::analyze_file(f.song.string());
  const audio::BeatTrack beats = audio::track_beats(a);
  ASSERT_GE(beats.beats.size(), 16u);
  const generate::Dance d = generate::generate_dance(ckpt, a, beats, {});

  EXPECT_EQ(d.motion.frames(), int(std::floor(a.duration() * 30 + 1e-4)) + 1);
  EXPECT_EQ(d.motion.beats, beats.beats);
  for (const auto& q : d.motion.local_rotations) ASSERT_NEAR(q.norm(), 1.0f, 1e-4f);
  // Intervals follow the beats (plus the holds before the first and after the last beat);
  // consecutive intervals share their key values, so the motion is continuous at beats.
  const auto& iv = d.curves.intervals;
  ASSERT_EQ(iv.size(), beats.beats.size() + 1);
  for (size_t m = 1; m < iv.size(); ++m) {
    EXPECT_DOUBLE_EQ(iv[m].begin_s, iv[m - 1].end_s);
    for (size_t c = 0; c < iv[m].curves.size(); ++c) ASSERT_EQ(iv[m].curves[c].p1, iv[m - 1].curves[c].p4);
  }
  for (const auto& in : iv)
    for (const auto& cv : in.curves) {
      ASSERT_GT(cv.u2, 0.0f);
      ASSERT_LT(cv.u2, cv.u3);
      ASSERT_LT(cv.u3, 1.0f);
    }
  // The pose at a beat frame is the key pose (to the frame grid's rounding of the time).
  const Eigen::MatrixXf poses = motion::to_pose_vectors(d.motion);
  const int k = int(std::lround(beats.beats[5] * 30));
  if (std::abs(k / 30.0 - beats.beats[5]) < 1e-3) {
    EXPECT_NEAR(poses(k, 1), iv[6].curves[1].p1, 1e-3);
  }
}

TEST(GenerateDance, SeedsChangeTheDanceAndRepeatExactly) {
  const Fixture& f = fixture();
  const fs::path a = f.dir / "a.json", b = f.dir / "b.json", c = f.dir / "c.json";
  const std::string base = f.song.string() + " --model " + f.model.string();
  ASSERT_EQ(run("generate " + base + " --seed 3 --out " + a.string()), 0);
  ASSERT_EQ(run("generate " + base + " --seed 3 --out " + b.string()), 0);
  ASSERT_EQ(run("generate " + base + " --seed 4 --out " + c.string()), 0);
  EXPECT_EQ(bytes(a), bytes(b));
  EXPECT_NE(bytes(a), bytes(c));
  const motion::Motion m = motion::read_motion_json(a.string());
  EXPECT_EQ(m.skeleton.joints(), 24);
  EXPECT_FALSE(m.beats.empty());
}

TEST(GenerateDance, SamplingSpreadsTheKeyPosesAroundThePrediction) {
  // A model that carries the dataset's key-pose spread samples around its predictions:
  // variation 0 is the mean dance, a larger variation moves the rotations further from
  // it (and never the pelvis position), the same seed repeats; bad metadata is an error.
  const Fixture& f = fixture();
  const auto cfg = model::ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
  model::StageModel s1(cfg, 1, 1), s2(cfg, 2, 2);
  const model::FeatureStats st1{std::vector<float>(52, 0.0f), std::vector<float>(52, 1.0f)};
  const model::FeatureStats st2{std::vector<float>(208, 0.0f), std::vector<float>(208, 1.0f)};
  const std::string spread = nlohmann::json(std::vector<float>(168, 0.05f)).dump();
  const fs::path with = f.dir / "with_spread.safetensors";
  model::save_checkpoint(with.string(), {&s1, &s2}, {{1, st1}, {2, st2}}, {{"key_pose_std", spread}});
  const model::Checkpoint ckpt = model::load_checkpoint(with.string());
  const audio::Analysis song = audio::analyze_file(f.song.string());
  const audio::BeatTrack beats = audio::track_beats(song);
  auto dance = [&](float variation, uint64_t seed) {
    generate::DanceOptions o;
    o.variation = variation;
    o.seed = seed;
    return generate::generate_dance(ckpt, song, beats, o);
  };
  const generate::Dance mean = dance(0, 1), a = dance(0.5f, 1), b = dance(0.5f, 1), wide = dance(1.5f, 1);
  auto rotation_gap = [&](const generate::Dance& x) {
    double sum = 0;
    for (size_t i = 0; i < x.motion.local_rotations.size(); ++i)
      sum += 1 - std::abs(x.motion.local_rotations[i].dot(mean.motion.local_rotations[i]));
    return sum;
  };
  EXPECT_EQ(a.motion.local_rotations.size(), mean.motion.local_rotations.size());
  EXPECT_GT(rotation_gap(a), 0.0);
  EXPECT_GT(rotation_gap(wide), rotation_gap(a));
  EXPECT_EQ(rotation_gap(a), rotation_gap(b));
  for (const auto& q : a.motion.local_rotations) ASSERT_NEAR(q.norm(), 1.0f, 1e-4f);

  const fs::path bad = f.dir / "bad_spread.safetensors";
  model::save_checkpoint(bad.string(), {&s1, &s2}, {{1, st1}, {2, st2}}, {{"key_pose_std", "[1, 2]"}});
  generate::DanceOptions sampled;
  sampled.variation = 0.5f;
  EXPECT_THROW(generate::generate_dance(model::load_checkpoint(bad.string()), song, beats, sampled), std::runtime_error);
}

TEST(GenerateCommand, SlopesAndFeetOptionsTakeEffect) {
  // --slopes model keeps the predicted slopes, knots (the default) replaces them; --feet free
  // leaves the generated legs alone, planted (the default) holds the feet. An option's value
  // must outlive parsing (--slopes once pointed into freed memory and aborted).
  const Fixture& f = fixture();
  const std::string base = "generate " + f.song.string() + " --model " + f.model.string();
  auto out = [&](const std::string& name) { return (f.dir / (name + ".json")).string(); };
  ASSERT_EQ(run(base + " --out " + out("default")), 0);
  for (const std::string opt : {"--slopes knots", "--slopes model", "--feet planted", "--feet free"})
    ASSERT_EQ(run(base + " " + opt + " --out " + out(opt.substr(2, opt.find(' ') - 2) + opt.substr(opt.find(' ') + 1))), 0) << opt;
  EXPECT_EQ(bytes(out("slopesknots")), bytes(out("default")));
  EXPECT_EQ(bytes(out("feetplanted")), bytes(out("default")));
  EXPECT_NE(bytes(out("slopesmodel")), bytes(out("default")));
  EXPECT_NE(bytes(out("feetfree")), bytes(out("default")));
  for (const std::string bad : {"--slopes sideways", "--feet bare"}) {
    EXPECT_NE(run(base + " " + bad + " --out " + out("bad")), 0) << bad;
    EXPECT_FALSE(fs::exists(out("bad"))) << bad;
  }
}

// A user's beats (--beats FILE) are the dance's beats; --tempo tracks at the given tempo; a
// beats file that is malformed or runs past the song is refused before anything is written.
TEST(GenerateCommand, BeatsAndTempoOptionsSetTheDancesBeats) {
  const Fixture& f = fixture();
  const std::string base = "generate " + f.song.string() + " --model " + f.model.string();
  const fs::path mine = f.dir / "my_beats.txt", json = f.dir / "beats_given.json";
  std::ofstream(mine) << "# every 0.6 s from 0.5 s\n";
  std::vector<double> given;
  for (double t = 0.5; t < 11.5; t += 0.6) given.push_back(t), std::ofstream(mine, std::ios::app) << t << "\n";
  ASSERT_EQ(run(base + " --beats " + mine.string() + " --out " + json.string()), 0);
  const auto beats = nlohmann::json::parse(std::ifstream(json))["beats"].get<std::vector<double>>();
  ASSERT_EQ(beats.size(), given.size());
  for (size_t i = 0; i < beats.size(); ++i) EXPECT_NEAR(beats[i], given[i], 1e-6) << i;

  const fs::path fast = f.dir / "tempo240.json";
  ASSERT_EQ(run(base + " --tempo 240 --out " + fast.string()), 0);  // the song is at 120 BPM
  const auto twice = nlohmann::json::parse(std::ifstream(fast))["beats"].get<std::vector<double>>();
  ASSERT_GT(twice.size(), 10u);
  EXPECT_NEAR((twice.back() - twice.front()) / double(twice.size() - 1), 0.25, 0.01);

  const fs::path never = f.dir / "never_beats.json";
  const fs::path late = f.dir / "late.txt", bad = f.dir / "bad.txt";
  std::ofstream(late) << "1.0\n2.0\n30.0\n";
  std::ofstream(bad) << "1.0\nbeat\n";
  EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet(base + " --beats " + late.string() + " --out " + never.string()),
                                              late.string(), "after the end of the song"));
  EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet(base + " --beats " + bad.string() + " --out " + never.string()),
                                              bad.string(), "line 2 is not a time"));
  // NaN too: the range is generate::check_tempo's, the C API's own check (tests/capi).
  for (const char* t : {"5", "500", "nan", "inf", "-120"})
    EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet(base + " --tempo " + t + " --out " + never.string()),
                                                std::string("tempo ") + t + " BPM", "is not in 30..400"))
        << t;
  EXPECT_NE(run(base + " --tempo 120 --beats " + mine.string() + " --out " + never.string()), 0);
  EXPECT_FALSE(fs::exists(never));
}

// The dance file lists the song's bars and phrases at the dance's beats, as `dancenet beats
// --json` finds them (the Blender add-on marks them); --bar-model FILE finds them by a user's
// model (here one meter of 5 beats), and is refused for a file that marks no bars.
TEST(GenerateCommand, TheDanceFileListsTheSongsBarsAndPhrases) {
  const Fixture& f = fixture();
  const std::string base = "generate " + f.song.string() + " --model " + f.model.string();
  const fs::path dance = f.dir / "bars.json";
  ASSERT_EQ(run(base + " --out " + dance.string()), 0);
  const nlohmann::json d = nlohmann::json::parse(std::ifstream(dance));
  const test::CommandResult beats = test::run_dancenet("beats " + f.song.string() + " --json");
  ASSERT_EQ(beats.status, 0) << beats;
  const nlohmann::json want = nlohmann::json::parse(beats.out);
  EXPECT_EQ(d["beats"], want["beats"]);
  EXPECT_EQ(d["bars"], want["downbeats"]);
  EXPECT_EQ(d["phrases"], want["phrase_starts"]);
  EXPECT_GE(d["bars"].size(), 4u);

  const fs::path model = test::write_flat_bar_model((f.dir / "five.json").string(), 5), mine = f.dir / "bars5.json";
  ASSERT_EQ(run(base + " --bar-model " + model.string() + " --out " + mine.string()), 0);
  const nlohmann::json m = nlohmann::json::parse(std::ifstream(mine));
  const std::vector<double> b = m["beats"], bars = m["bars"];
  ASSERT_GE(bars.size(), 2u);
  const size_t first = size_t(std::find(b.begin(), b.end(), bars[0]) - b.begin());
  ASSERT_LT(first + 5, b.size());
  EXPECT_EQ(bars[1], b[first + 5]);
  const std::vector<double> phrases = m["phrases"];  // two bars of 5
  ASSERT_GE(phrases.size(), 2u);
  const size_t start = size_t(std::find(b.begin(), b.end(), phrases[0]) - b.begin());
  ASSERT_LT(start + 10, b.size());
  EXPECT_EQ(phrases[1], b[start + 10]);
  const fs::path glb = f.dir / "bars.glb";
  EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet(base + " --bar-model " + model.string() + " --out " + glb.string()),
                                              model.string(), "(.json)"));
  EXPECT_FALSE(fs::exists(glb));
}

TEST(GenerateCommand, WritesGltfInBothSamplingsAndBvh) {
  const Fixture& f = fixture();
  const std::string base = "generate " + f.song.string() + " --model " + f.model.string();
  const fs::path glb = f.dir / "d.glb", gltf = f.dir / "d.gltf", bvh = f.dir / "d.bvh";
  ASSERT_EQ(run(base + " --fps 60 --out " + glb.string()), 0);
  ASSERT_EQ(run(base + " --sampling curves --out " + gltf.string()), 0);
  ASSERT_EQ(run(base + " --out " + bvh.string()), 0);
  const exporter::GltfSummary s = exporter::summarize_gltf(glb.string());
  EXPECT_EQ(s.joints.size(), 24u);
  EXPECT_NEAR(s.duration_s, 12.4, 0.1);
  EXPECT_TRUE(fs::exists(f.dir / "d.bin"));
  EXPECT_EQ(motion::read_bvh(bvh.string()).skeleton.joints(), 24);
}

TEST(GenerateCommand, BadInputFailsAndWritesNothing) {
  const Fixture& f = fixture();
  const fs::path out = f.dir / "never.glb";
  // Silence: no beats, no file.
  const fs::path quiet = f.dir / "quiet.wav";
  audio::write_audio(quiet.string(), std::vector<float>(22050 * 5, 0.0f), 22050);
  EXPECT_NE(run("generate " + quiet.string() + " --model " + f.model.string() + " --out " + out.string()), 0);
  // Missing music, a model that is not a checkpoint, an output folder that does not exist.
  EXPECT_NE(run("generate " + (f.dir / "missing.wav").string() + " --model " + f.model.string() + " --out " + out.string()), 0);
  EXPECT_NE(run("generate " + f.song.string() + " --model " + f.song.string() + " --out " + out.string()), 0);
  EXPECT_NE(run("generate " + f.song.string() + " --model " + f.model.string() + " --out " + (f.dir / "no/such/dir/x.glb").string()), 0);
  EXPECT_FALSE(fs::exists(out));
}

// Curves exist only in glTF and FBX: asking for them with a frames-only format is a one-line error
// naming the option and the format before any work, not a file without the curves.
TEST(GenerateCommand, SamplingCurvesWithAFramesOnlyFormatIsAnError) {
  const Fixture& f = fixture();
  for (const std::string ext : {".bvh", ".json"}) {
    const fs::path out = f.dir / ("curves" + ext);
    const test::CommandResult r = test::run_dancenet("generate " + f.song.string() + " --model " + f.model.string() +
                                                     " --sampling curves --out " + out.string());
    EXPECT_TRUE(test::fails_with_one_clear_line(r, out.string(), "sampling 'curves' applies to .glb, .gltf and .fbx only, not to " + ext));
    EXPECT_FALSE(fs::exists(out)) << ext;
  }
}

}  // namespace
}  // namespace dancenet
