// The web player file without a browser (player_browser_test.cpp plays it in chromium): what
// the page embeds (the glTF writer's own .glb, the song as Ogg Vorbis that decodes back to the
// song's length, beats and bars, by a user's bar model too, from `view` and `generate`), its size for a 3-minute song, and
// the one-line errors of `dancenet view` and `generate --out X.html` on bad input, which write
// nothing.
#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/export/player.hpp"

#include "export/export_test_util.hpp"

#include "common/command.hpp"
#include "common/files.hpp"
#include "common/flat_bar_model.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace tinygltf {
std::string base64_decode(std::string const& s);  // exported by Debian's libtinygltf.so
}

namespace dancenet::exporter {
namespace {

namespace fs = std::filesystem;

// A click track at 120 BPM: a short 1 kHz burst on every beat, and every 4th beat a bass
// note (110 Hz) under it, so there are bars to find.
std::vector<float> clicks(double seconds, int rate) {
  std::vector<float> s(size_t(seconds * rate));
  for (size_t i = 0; i < s.size(); ++i) {
    const double t = double(i) / rate, in_beat = std::fmod(t, 0.5), decay = 1 - in_beat / 0.1;
    if (in_beat >= 0.1) continue;
    const bool downbeat = std::fmod(t, 2.0) < 0.1;
    s[i] = float(decay * (0.3 * std::sin(2 * M_PI * 1000 * t) + (downbeat ? 0.6 * std::sin(2 * M_PI * 110 * t) : 0.0)));
  }
  return s;
}

TEST(Player, EmbedsTheGltfWritersDanceAndTheSong) {
  test::TempDir dir;
  const std::string song = dir.file("song.wav");
  audio::write_audio(song, clicks(8, 44100), 44100);
  motion::Motion m = testing::smooth_motion(200, 30, 3);  // beats every 0.5 s, as the clicks

  write_player(dir.file("page.html"), {{"mine", &m}}, {song});
  const std::string page = test::read_bytes(dir.file("page.html"));
  const nlohmann::json data = testing::page_data(page);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["title"], "song.wav");
  EXPECT_EQ(data["beats"], m.beats);
  // The bars are audio::track_bars's on the song at the dance's beats.
  const audio::BarTrack bars = audio::track_bars(audio::analyze(audio::load_audio(song).samples), m.beats);
  EXPECT_EQ(data["downbeats"], bars.downbeats);
  EXPECT_EQ(data["beats_per_bar"], bars.beats_per_bar);
  EXPECT_GE(bars.downbeats.size(), 3u);
  // ... and its phrases, which the page counts (1 to 8 over two bars of 4/4).
  EXPECT_EQ(data["phrase_starts"], bars.phrase_starts);
  EXPECT_EQ(data["beat_in_phrase"], bars.beat_in_phrase);
  EXPECT_FALSE(bars.phrase_starts.empty());
  ASSERT_EQ(data["dancers"].size(), 1u);
  EXPECT_EQ(data["dancers"][0]["label"], "mine");
  GltfOptions gltf;
  gltf.song = "song.wav";
  EXPECT_EQ(tinygltf::base64_decode(data["dancers"][0]["glb"]), glb_bytes(m, gltf, "x.glb"));
  // The song comes back from its Vorbis with its length, mono at 22.05 kHz.
  test::write_bytes(dir.file("back.ogg"), tinygltf::base64_decode(data["audio"]));
  const audio::Audio back = audio::load_audio(dir.file("back.ogg"));
  EXPECT_NEAR(back.duration(), 8.0, 1e-3);
  // three.js is in the page, as data: URLs of an import map; nothing else is loaded.
  EXPECT_NE(page.find("\"three\":\"data:text/javascript;base64,"), std::string::npos);
  EXPECT_NE(page.find("\"three/examples/jsm/loaders/GLTFLoader.js\":\"data:"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

// `view --bar-model` and `generate --out X.html --bar-model`: the timeline's bars by the user's
// model (one meter of 5 beats here); any other output refuses the model and writes nothing.
TEST(Player, ViewAndGenerateMarkTheBarsOfTheUsersBarModel) {
  test::TempDir dir;
  const std::string song = dir.file("song.wav");
  audio::write_audio(song, clicks(8, 22050), 22050);
  const std::string motion = dir.file("m.json");
  export_motion(motion, testing::smooth_motion(200, 30, 3));
  const std::string model = test::write_flat_bar_model(dir.file("five.json"), 5);
  for (const std::string command : {"view '" + motion + "' --music '" + song + "'", "generate '" + song + "'"}) {
    const std::string page = dir.file("page.html");
    const test::CommandResult r = test::run_dancenet(command + " --out '" + page + "' --bar-model '" + model + "'");
    ASSERT_EQ(r.status, 0) << r;
    const nlohmann::json data = testing::page_data(test::read_bytes(page));
    EXPECT_EQ(data["beats_per_bar"], 5) << command;
    ASSERT_GE(data["downbeats"].size(), 2u) << command;
    // 5 beats of 0.5 s: the motion's own beats for view, tracked ones (to a frame) for generate
    EXPECT_NEAR(data["downbeats"][1].get<double>() - data["downbeats"][0].get<double>(), 2.5,
                command.rfind("view", 0) == 0 ? 1e-9 : 0.05) << command;
    fs::remove(page);
  }
  const std::string glb = dir.file("dance.glb");
  EXPECT_TRUE(test::fails_with_one_clear_line(
      test::run_dancenet("generate '" + song + "' --out '" + glb + "' --bar-model '" + model + "'"), model, "web player page"));
  EXPECT_FALSE(fs::exists(glb));
}

// The size budget: a 3-minute song's page under ~10 MB.
TEST(Player, ThreeMinutePageStaysUnderTenMegabytes) {
  test::TempDir dir;
  const std::string song = dir.file("song.wav");
  audio::write_audio(song, clicks(180, 22050), 22050);
  motion::Motion m = testing::smooth_motion(180 * 30 + 1, 30, 5);
  ExportOptions eo;
  eo.player.music = song;
  export_motion(dir.file("long.html"), m, eo);
  const double mb = double(fs::file_size(dir.file("long.html"))) / 1e6;
  std::printf("[player] 3-minute page: %.2f MB\n", mb);
  EXPECT_LT(mb, 10.0);
}

TEST(Player, WriterRefusesWhatItCannotWrite) {
  test::TempDir dir;
  const motion::Motion m = testing::smooth_motion(10, 30, 1);
  const std::string page = dir.file("p.html");
  EXPECT_TRUE(test::is_one_clear_line(test::error_message([&] { write_player(page, {{"a", &m}}, {}); }), page, "needs the song"));
  EXPECT_TRUE(test::is_one_clear_line(test::error_message([&] { write_player(page, {}, {"x.wav"}); }), page, "no dance"));
  EXPECT_TRUE(test::is_one_clear_line(test::error_message([&] { export_motion(page, m); }), page, "needs the song"));
  motion::Motion broken = m;
  broken.root_positions[3].x() = std::nanf("");
  const std::string song = dir.file("song.wav");
  audio::write_audio(song, clicks(1, 22050), 22050);
  EXPECT_TRUE(test::is_one_clear_line(test::error_message([&] { write_player(page, {{"bad", &broken}}, {song}); }), page,
                                      "dance 'bad'"));
  const std::string missing = dir.file("missing.wav");
  EXPECT_TRUE(test::is_one_clear_line(test::error_message([&] { write_player(page, {{"a", &m}}, {missing}); }), missing));
  EXPECT_FALSE(fs::exists(page));
}

// Each bad command line: a non-zero exit, one line on stderr naming what is wrong, no page.
TEST(Player, BadCommandLinesWriteNothing) {
  test::TempDir dir;
  const std::string song = dir.file("song.wav");
  audio::write_audio(song, clicks(3, 22050), 22050);
  const std::string motion = dir.file("m.json");
  motion::Motion m = testing::smooth_motion(30, 30, 2);
  export_motion(motion, m);
  const std::string garbage = dir.write("garbage.bvh", "HIERARCHY\nROOT oops {\n");
  const std::string out = dir.file("page.html");
  struct Case {
    std::string args, names;
  };
  const std::vector<Case> cases = {
      {"view '" + motion + "' --music '" + dir.file("none.wav") + "' --out '" + out + "'", dir.file("none.wav")},
      {"view '" + garbage + "' --music '" + song + "' --out '" + out + "'", garbage},
      {"view '" + motion + "' --music '" + song + "' --compare '" + dir.file("none.json") + "' --out '" + out + "'",
       dir.file("none.json")},
      {"view '" + motion + "' --music '" + song + "' --out '" + dir.file("page.png") + "'", dir.file("page.png")},
      {"view '" + motion + "' --music '" + song + "' --out '" + dir.file("no/page.html") + "'", dir.file("no/page.html")},
      {"view '" + motion + "' --music '" + song + "' --out '" + out + "' --colour red", "--colour"},
      {"view '" + motion + "' --out '" + out + "'", "--music"},
      {"view '" + motion + "' --music '" + song + "' --out '" + out + "' --bar-model '" + garbage + "'", garbage},
      {"generate '" + dir.file("none.wav") + "' --out '" + out + "'", dir.file("none.wav")},
      {"generate '" + song + "' --out '" + out + "' --sampling curves", out},
      {"generate '" + song + "' --out '" + out + "' --bar-model '" + garbage + "'", garbage},
      // the model is read before the song: a missing song with a bad model names the model
      {"generate '" + dir.file("none.wav") + "' --out '" + out + "' --bar-model '" + garbage + "'", garbage},
  };
  for (const Case& c : cases) {
    const test::CommandResult r = test::run_dancenet(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    std::string err = r.err;
    while (!err.empty() && err.back() == '\n') err.pop_back();
    EXPECT_TRUE(test::is_one_clear_line(err, c.names)) << c.args;
    EXPECT_FALSE(fs::exists(out)) << c.args;
    EXPECT_FALSE(fs::exists(dir.file("page.png"))) << c.args;
  }
}

}  // namespace
}  // namespace dancenet::exporter
