// prepare on a small synthetic dataset: every pair becomes a song with consistent arrays,
// curve targets reproduce the dance between key poses, the written beats are the cache's
// beats (bad ones skip the pair), dances sharing a music file stay in one split,
// mismatched pairs are skipped by name and counted, and an interrupted run resumes from
// its parts.
#include "dancenet/audio/io.hpp"
#include "dancenet/core/json_file.hpp"
#include "dancenet/core/threads.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/data/prepare.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"

#include "common/synth_corpus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <utility>

namespace dancenet::data {
namespace {

namespace fs = std::filesystem;

// One synthetic dataset shared by the tests (made once: it is the slow part).
const std::string& synth_root() { return test::synth_corpus({3, 14, 11}).root; }

// The synth folder's index.json.
nlohmann::json synth_index() { return core::read_json_file(synth_root() + "/index.json", "index"); }

// An empty folder `name` beside the shared synth folder.
std::string folder_beside(const std::string& name) {
  const fs::path dir = fs::path(synth_root()).parent_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// Makes `dir` a synth-format folder: the shared folder's index, listing `items` instead.
void write_index(const std::string& dir, const nlohmann::json& items) {
  nlohmann::json index = synth_index();
  index["items"] = items;
  std::ofstream(fs::path(dir) / "index.json") << index.dump();
}

// An item of the shared folder with its paths made relative to a folder beside it, so no
// audio is copied.
nlohmann::json item_from_beside(const nlohmann::json& item) {
  nlohmann::json out = item;
  for (const char* key : {"music", "motion", "beats"}) out[key] = "../synth/" + item[key].get<std::string>();
  return out;
}

PrepareOptions options(const std::string& out) {
  PrepareOptions o;
  o.format = Format::kSynth;
  o.root = synth_root();
  o.out = out;
  o.window = {8, 4};
  o.test_fraction = 0.34;
  o.progress = Progress::Mode::kSilent;
  return o;
}

TEST(Prepare, SynthPairsBecomeConsistentSongs) {
  const std::string out = fs::path(synth_root()).parent_path() / "all.cache";
  const PrepareSummary s = prepare_dataset(options(out));
  EXPECT_EQ(s.pairs, 3);
  EXPECT_EQ(s.prepared, 3);
  EXPECT_TRUE(s.skipped.empty());
  EXPECT_EQ(s.test_songs, 1);
  EXPECT_GT(s.mean_beat_f_measure, 0.8);  // the tracker finds the synthetic beats
  EXPECT_FALSE(fs::exists(out + ".parts"));
  const Cache c = Cache::open(out);
  ASSERT_EQ(c.num_songs(), 3);
  EXPECT_EQ(c.summary().at("prepared"), 3);
  EXPECT_FALSE(c.windows().empty());
  const SongView v = c.song(0);
  EXPECT_FALSE(v.style.empty());
  EXPECT_GT(v.beats, 14);  // ≥ 80 BPM over ~14 s
  EXPECT_GT(v.num_true_beats, 0);

  // Curve targets: rebuilding interval 2's curves from the stored numbers and the key poses
  // must reproduce the dance's pose vectors at its in-between frames (a wrong layout would not).
  const motion::Motion dance = motion::read_phantomdance(synth_root() + "/" + v.info->at("motion").get<std::string>());
  const Eigen::MatrixXf poses = motion::to_pose_vectors(dance);
  const int m = 2;
  const int f0 = std::lround(v.beat_times[m] * v.fps), f1 = std::lround(v.beat_times[m + 1] * v.fps);
  ASSERT_GT(f1 - f0, 3);
  double err = 0, range = 0;
  int n = 0;
  for (int p = 0; p < kPoseDim; ++p) {
    const float* k = v.curves + size_t(m) * kCurveDim + p * 8;
    motion::HermiteCurve curve;
    curve.p1 = v.key_poses[m * kPoseDim + p];
    curve.p4 = v.key_poses[(m + 1) * kPoseDim + p];
    curve.u2 = k[0], curve.p2 = k[1], curve.u3 = k[2], curve.p3 = k[3];
    curve.s1 = k[4], curve.s2 = k[5], curve.s3 = k[6], curve.s4 = k[7];
    EXPECT_EQ(curve.p1, poses(f0, p));
    for (int f = f0 + 1; f < f1; ++f) {
      err += std::pow(curve(float(f - f0) / (f1 - f0)) - poses(f, p), 2);
      range += std::pow(poses(f, p) - curve.p1, 2);
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(err / n), 0.01) << "rms " << std::sqrt(err / n) << " vs motion rms " << std::sqrt(range / n);
}

TEST(Prepare, SynthCacheBeatsAreTheWrittenBeats) {
  const std::string out = fs::path(synth_root()).parent_path() / "written.cache";
  prepare_dataset(options(out));
  const Cache c = Cache::open(out);
  ASSERT_EQ(c.num_songs(), 3);
  for (int i = 0; i < c.num_songs(); ++i) {
    const SongView v = c.song(i);
    const nlohmann::json written =
        core::read_json_file(synth_root() + "/beats/" + v.name + ".json", "beats").at("beats");
    const int frames = motion::read_phantomdance(synth_root() + "/" + v.info->at("motion").get<std::string>()).frames();
    // Every written beat inside the dance is a key-pose time (the synthetic beats are far
    // more than key_frames' 3 frames apart), exactly: the tracker's beats are off by ms.
    std::vector<double> inside;
    for (double b : written.get<std::vector<double>>())
      if (std::lround(b * v.fps) < frames) inside.push_back(b);
    ASSERT_EQ(v.beats, static_cast<int>(inside.size())) << v.name;
    for (int b = 0; b < v.beats; ++b) EXPECT_EQ(v.beat_times[b], inside[b]) << v.name << " beat " << b;
    EXPECT_EQ(v.num_true_beats, static_cast<int>(written.size()));
  }
  EXPECT_GT(c.summary().at("mean_beat_f_measure").get<double>(), 0.8);  // still scored
}

TEST(Prepare, BadWrittenBeatsSkipThePairNamingTheFile) {
  const nlohmann::json good = synth_index().at("items").at(0);
  const nlohmann::json true_beats = core::read_json_file(synth_root() + "/" + good.at("beats").get<std::string>(), "beats");
  const double music_s = good.at("duration_s");
  auto beats_with = [&](const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json b = true_beats;
    change(b.at("beats"));
    return b;
  };
  const std::map<std::string, nlohmann::json> bad{
      {"unsorted", beats_with([](nlohmann::json& b) { std::swap(b[3], b[4]); })},
      {"nan", beats_with([](nlohmann::json& b) { b[5] = std::nan(""); })},  // JSON writes NaN as null
      {"late", beats_with([&](nlohmann::json& b) { b.push_back(music_s + 1.0); })},
      {"early", beats_with([](nlohmann::json& b) { b[0] = -0.25; })},
      {"single", beats_with([](nlohmann::json& b) { b = nlohmann::json::array({1.0}); })},
  };
  nlohmann::json items = nlohmann::json::array({item_from_beside(good)});
  for (const auto& [name, beats] : bad) {
    nlohmann::json item = item_from_beside(good);
    item["id"] = name;
    item["beats"] = name + ".json";
    items.push_back(item);
  }
  const std::string root = folder_beside("badbeats");
  write_index(root, items);
  for (const auto& [name, beats] : bad) std::ofstream(fs::path(root) / (name + ".json")) << beats.dump();

  PrepareOptions o = options(root + "/bad.cache");
  o.root = root;
  testing::internal::CaptureStderr();
  const PrepareSummary s = prepare_dataset(o);
  const std::string warnings = testing::internal::GetCapturedStderr();
  EXPECT_EQ(s.prepared, 1);
  ASSERT_EQ(s.skipped.size(), bad.size());
  const std::map<std::string, std::string> expected{{"unsorted", "not increasing"}, {"nan", "not a finite number"},
                                                    {"late", "outside the music"}, {"early", "outside the music"},
                                                    {"single", "fewer than 2 beats"}};
  for (const auto& [name, problem] : expected) {
    const std::string file = (fs::path(root) / (name + ".json")).string();
    bool found = false;
    for (const auto& k : s.skipped)
      if (k.reason.find(file) != std::string::npos) {
        found = true;
        EXPECT_NE(k.reason.find(problem), std::string::npos) << k.reason;
      }
    EXPECT_TRUE(found) << name << " was not skipped naming " << file;
    EXPECT_NE(warnings.find("warning: skipping"), std::string::npos);
    EXPECT_NE(warnings.find(file + ": "), std::string::npos) << warnings;
  }
}

TEST(Prepare, DancesSharingAMusicFileStayInOneSplit) {
  // Two dances per song (the second a copy of the first under its own id and file), as
  // `dancenet synth` writes several dances of one song: with 3 songs and half held out, two
  // songs (four pairs) go to test; splitting the six pairs one by one would hold out three,
  // so some song would be in both splits.
  nlohmann::json items = nlohmann::json::array();
  const std::string root = folder_beside("shared");
  const nlohmann::json songs = synth_index().at("items");
  for (const auto& song : songs) {
    nlohmann::json first = item_from_beside(song), second = first;
    second["id"] = song.at("id").get<std::string>() + "_dance1";
    second["dance"] = 1;
    second["motion"] = second["id"].get<std::string>() + ".json";
    fs::copy_file(synth_root() + "/" + song.at("motion").get<std::string>(), fs::path(root) / second["motion"]);
    items.push_back(first);
    items.push_back(second);
  }
  nlohmann::json again = items[0];  // a repeated id is left out (pair names must be unique)
  again["motion"] = items[1]["motion"];
  items.push_back(again);
  write_index(root, items);

  PrepareOptions o = options(root + "/shared.cache");
  o.root = root;
  o.test_fraction = 0.5;
  const PrepareSummary s = prepare_dataset(o);
  EXPECT_EQ(s.prepared, 6);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_NE(s.skipped[0].reason.find("same id " + again["id"].get<std::string>()), std::string::npos)
      << s.skipped[0].reason;
  EXPECT_EQ(s.test_songs, 4);
  const Cache c = Cache::open(o.out);
  ASSERT_EQ(c.num_songs(), 6);
  std::map<std::string, std::set<Split>> splits_of_music;
  for (int i = 0; i < c.num_songs(); ++i) splits_of_music[c.song(i).info->at("music")].insert(c.song(i).split);
  ASSERT_EQ(splits_of_music.size(), 3u);
  for (const auto& [music, splits] : splits_of_music) EXPECT_EQ(splits.size(), 1u) << music << " is in both splits";
}

TEST(Prepare, MismatchedPairsAreSkippedByNameAndCounted) {
  // A PhantomDance-layout folder: one good pair, music shorter than its dance, a corrupt
  // motion file, silent music, and an audio file without a dance.
  const fs::path dir = fs::path(synth_root()).parent_path() / "pd";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path synth(synth_root());
  std::string first;
  for (auto& e : fs::directory_iterator(synth / "motion")) first = e.path().stem().string();
  fs::copy_file(synth / "motion" / (first + ".json"), dir / "good.json");
  fs::copy_file(synth / "music" / (first + ".wav"), dir / "good.wav");
  fs::copy_file(synth / "motion" / (first + ".json"), dir / "short.json");
  const audio::Audio a = audio::load_audio((synth / "music" / (first + ".wav")).string());
  audio::write_audio((dir / "short.wav").string(), std::vector<float>(a.samples.begin(), a.samples.begin() + a.samples.size() / 2), a.sample_rate);
  std::ofstream(dir / "corrupt.json") << "{\"bone_name\": [\"Pelvis\"], \"root_positions\": [[0, 1";
  fs::copy_file(synth / "music" / (first + ".wav"), dir / "corrupt.wav");
  fs::copy_file(synth / "motion" / (first + ".json"), dir / "silent.json");
  audio::write_audio((dir / "silent.wav").string(), std::vector<float>(a.samples.size(), 0.0f), a.sample_rate);
  fs::copy_file(synth / "music" / (first + ".wav"), dir / "lonely.wav");

  PrepareOptions o = options((dir / "pd.cache").string());
  o.format = Format::kPhantomDance;
  o.root = dir.string();
  const PrepareSummary s = prepare_dataset(o);
  EXPECT_EQ(s.pairs, 4);
  EXPECT_EQ(s.prepared, 1);
  ASSERT_EQ(s.skipped.size(), 4u);
  auto reason = [&](const std::string& file) {
    for (const auto& k : s.skipped)
      if (k.file == file) return k.reason;
    return std::string("<not skipped>");
  };
  EXPECT_NE(reason("short.json").find("shorter than the dance"), std::string::npos) << reason("short.json");
  EXPECT_NE(reason("corrupt.json").find("corrupt.json"), std::string::npos) << reason("corrupt.json");
  EXPECT_NE(reason("silent.json").find("no beats"), std::string::npos) << reason("silent.json");
  EXPECT_NE(reason("lonely.wav").find("no motion"), std::string::npos) << reason("lonely.wav");
  const Cache c = Cache::open(o.out);
  EXPECT_EQ(c.song(0).name, "good");
  EXPECT_EQ(c.summary().at("skipped"), 4);
}

TEST(Prepare, ResumesFromPartsAndRedoesChangedPairs) {
  const std::string out = fs::path(synth_root()).parent_path() / "resume.cache";
  PrepareOptions o = options(out);
  o.keep_parts = true;
  const PrepareSummary first = prepare_dataset(o);
  EXPECT_EQ(first.reused, 0);
  const Cache before = Cache::open(out);
  std::vector<SongData> first_songs;
  for (int i = 0; i < before.num_songs(); ++i) first_songs.push_back(before.song_data(i));
  const std::vector<Window> first_windows = before.windows();
  // As if the run had been killed after its parts were written: the cache is rebuilt from them.
  fs::remove(out);
  const PrepareSummary second = prepare_dataset(o);
  EXPECT_EQ(second.reused, 3);
  const Cache after = Cache::open(out);
  ASSERT_EQ(after.num_songs(), 3);
  for (int i = 0; i < 3; ++i) {
    const SongData d = after.song_data(i);
    EXPECT_TRUE(d.curves == first_songs[i].curves && d.key_poses == first_songs[i].key_poses &&
                d.beat_features == first_songs[i].beat_features && d.beats == first_songs[i].beats)
        << d.name;
  }
  EXPECT_EQ(after.windows(), first_windows);
  // A damaged part is redone rather than trusted.
  for (auto& e : fs::directory_iterator(out + ".parts")) {
    std::ofstream(e.path(), std::ios::trunc) << "garbage";
    break;
  }
  EXPECT_EQ(prepare_dataset(o).reused, 2);
}

// Pairs are prepared on every core; the cache (skips included) is the same byte for byte at
// 1 and 3 threads, and the skips are listed in discovery (name) order. The folder's first
// pair is a 45-second song, so with 3 threads it finishes last, and two pairs whose beats are
// bad (found at once) lie among the short songs.
TEST(Prepare, TheCacheDoesNotDependOnTheThreadCount) {
  const std::string dir = folder_beside("threads");
  const std::string long_root = test::synth_corpus({1, 45, 12}).root;
  nlohmann::json items = nlohmann::json::array();
  nlohmann::json first = core::read_json_file(long_root + "/index.json", "index")["items"][0];
  for (const char* key : {"music", "motion", "beats"}) first[key] = long_root + "/" + first[key].get<std::string>();
  first["id"] = "long";  // pairs are taken in name order: "long" first, "single" and "unsorted" among the rest
  items.push_back(first);
  const nlohmann::json shorts = synth_index()["items"];
  auto bad = [&](const char* name) {  // the first short song's pair with beats of its own
    nlohmann::json b = item_from_beside(shorts[0]);
    b["id"] = name;
    b["beats"] = std::string(name) + ".json";
    return b;
  };
  items.push_back(item_from_beside(shorts[0]));
  items.push_back(bad("unsorted"));
  for (size_t i = 1; i < shorts.size(); ++i) items.push_back(item_from_beside(shorts[i]));
  items.push_back(bad("single"));
  write_index(dir, items);
  std::ofstream(fs::path(dir) / "unsorted.json") << R"({"beats": [1.0, 3.0, 2.0, 4.0]})";
  std::ofstream(fs::path(dir) / "single.json") << R"({"beats": [1.0]})";
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  struct Threads {  // restored however the test ends
    int before = core::num_threads();
    ~Threads() { core::set_num_threads(before); }
  } restore;
  std::string caches[2];
  std::vector<std::string> skipped[2];
  for (int k = 0; k < 2; ++k) {
    core::set_num_threads(k == 0 ? 1 : 3);
    PrepareOptions o = options(dir + "/t" + std::to_string(k) + ".cache");
    o.root = dir;
    testing::internal::CaptureStderr();
    const PrepareSummary sum = prepare_dataset(o);
    testing::internal::GetCapturedStderr();
    for (const auto& skip : sum.skipped) skipped[k].push_back(skip.reason);
    caches[k] = bytes(o.out);
  }
  ASSERT_EQ(skipped[0].size(), 2u) << ::testing::PrintToString(skipped[0]);
  EXPECT_NE(skipped[0][0].find("single.json"), std::string::npos) << skipped[0][0];  // in name order
  EXPECT_NE(skipped[0][1].find("unsorted.json"), std::string::npos) << skipped[0][1];
  EXPECT_EQ(skipped[0], skipped[1]);
  ASSERT_FALSE(caches[0].empty());
  EXPECT_TRUE(caches[0] == caches[1]);
}

TEST(Prepare, BadRootsAndOptionsAreClearErrors) {
  PrepareOptions o = options("/tmp/never.cache");
  o.root = "/nonexistent/folder";
  EXPECT_THROW(prepare_dataset(o), std::runtime_error);
  o = options("/tmp/never.cache");
  o.window = {8, 9};
  EXPECT_THROW(prepare_dataset(o), std::runtime_error);
  o = options("/tmp/never.cache");
  o.format = Format::kBvh;  // no .bvh files at all
  EXPECT_THROW(prepare_dataset(o), std::runtime_error);
}

TEST(Discover, AistppMusicIdIsTheFifthField) {
  EXPECT_EQ(aistpp_music_id("gBR_sBM_cAll_d04_mBR0_ch01"), "mBR0");
  EXPECT_EQ(aistpp_music_id("gBR_sBM_cAll_d04"), "");
  EXPECT_EQ(aistpp_music_id("a_b_c_d_e"), "e");
  EXPECT_THROW(parse_format("mp4"), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::data
