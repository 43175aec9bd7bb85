// The web player in a real browser: Debian's chromium, headless, WebGL through SwiftShader,
// driven by tools/consumers/player-check.mjs (npm puppeteer-core). One song and its pages
// are made once (`dancenet generate --out dance.html`, and `dancenet view --compare` of two
// dances) and one browser start reads them, in one test (ctest runs each test in its own
// process, so more tests would mean more browser starts); its checks are the functions below: console errors, network use,
// the audio's duration, the scene's bone world positions after seeking (compared with our
// forward kinematics of the same dance, read from the .json generate writes beside the page),
// the count shown after seeking (the beat's place in its phrase), a screenshot, and a short
// playback at 0.5× driven by the speed menu and the play button.
#include "dancenet/export/png.hpp"
#include "dancenet/motion/formats.hpp"

#include "export/consumer_util.hpp"

#include "common/files.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace dancenet::exporter {
namespace {

using namespace testing;

constexpr double kShotTime = 2.0;
const std::vector<double> kTimes = {0.0, 1.0, 2.5, 3.9, 5.5};

struct Pages {
  test::TempDir dir;
  double song_seconds = 0;
  motion::Motion dance, second;  // dance.json (= dance.html's dance), second.bvh
  nlohmann::json report;         // player-check.mjs's output: pages[0] dance.html, [1] compare.html
  const nlohmann::json& page(int i) const { return report["pages"][i]; }
};

// Makes the pages and runs the browser on them.
std::unique_ptr<Pages> make_pages() {
  auto p = std::make_unique<Pages>();
  const std::string d = p->dir.path();
  generate_dances(d, {"dance.html", "dance.json", "second.bvh --seed 2"});
  p->song_seconds = audio::load_audio(d + "/song.wav").duration();
  p->dance = motion::read_motion(d + "/dance.json");
  p->second = motion::read_motion(d + "/second.bvh");
  const test::CommandResult view = test::run_dancenet("view '" + d + "/dance.json' --music '" + d + "/song.wav' --compare '" +
                                                      d + "/second.bvh' --out '" + d + "/compare.html'");
  if (view.status != 0) throw std::runtime_error("dancenet view failed: " + view.err);
  nlohmann::json spec;
  spec["pages"] = {{{"path", d + "/dance.html"}, {"times", kTimes}, {"screenshot", d + "/shot.png"},
                    {"shot_time", kShotTime}, {"play_ms", 700}, {"speed", 0.5}},
                   {{"path", d + "/compare.html"}, {"times", {0.5, 3.0}}}};
  test::write_bytes(d + "/spec.json", spec.dump());
  const std::string out = run_consumer(std::string("node '") + DANCENET_SOURCE_DIR + "/tools/consumers/player-check.mjs' '" +
                                           d + "/spec.json'",
                                       "player-check.mjs (chromium + puppeteer-core)");
  const size_t last_line = out.rfind("\n{");  // the JSON; chromium may say things on stderr before it
  p->report = nlohmann::json::parse(last_line == std::string::npos ? out : out.substr(last_line + 1));
  return p;
}

Eigen::Vector3d vec3(const nlohmann::json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

// The largest distance between the page's bone world positions of dancer `i` (its floor
// offset taken off) and our forward kinematics of `m` at song time t (frames slerped, as
// three's LINEAR tracks are), bones matched by name.
double bone_error(const nlohmann::json& page, const nlohmann::json& positions, int i, const motion::Motion& m, double t) {
  const nlohmann::json& dancer = page["dancers"][i];
  const Eigen::Vector3d offset = vec3(dancer["offset"]);
  const Pose want = motion_pose(m, std::min(t, (m.frames() - 1) / double(m.fps)));
  double err = 0;
  for (size_t b = 0; b < dancer["joints"].size(); ++b) {
    const int j = m.skeleton.index(dancer["joints"][b].get<std::string>());
    EXPECT_GE(j, 0) << dancer["joints"][b];
    if (j < 0) continue;
    const Eigen::Vector3d got = vec3(positions[i][b]) - offset;
    err = std::max(err, (got - want.positions[j].cast<double>()).norm());
  }
  EXPECT_EQ(dancer["joints"].size(), size_t(m.skeleton.joints()));
  return err;
}

void loads_without_errors_or_network(const Pages& pages) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(pages.page(i)["errors"].empty()) << pages.page(i)["path"] << ": " << pages.page(i)["errors"].dump(1);
    EXPECT_TRUE(pages.page(i)["external"].empty()) << pages.page(i)["path"] << " asked the network for " << pages.page(i)["external"].dump(1);
    EXPECT_GT(pages.page(i)["beats"].get<int>(), 4);
    EXPECT_GT(pages.page(i)["downbeats"].get<int>(), 1);
  }
}

void bones_match_forward_kinematics_after_seeking(const Pages& pages) {
  double worst = 0;
  for (const auto& s : pages.page(0)["samples"]) {
    const double t = s["time"];
    EXPECT_NEAR(t, s["requested"].get<double>(), 1e-4);
    worst = std::max(worst, bone_error(pages.page(0), s["positions"], 0, pages.dance, t));
  }
  std::printf("[chromium] dance.html: bone world positions within %.2e m of FK at %zu times\n", worst, kTimes.size());
  EXPECT_LT(worst, 1e-3);
}

// After each seek the count shows the place in its phrase, from 1, of the last beat at or before
// that time (nothing before the first beat), from the page's own beats and phrases.
void count_is_the_beats_place_in_its_phrase(const Pages& pages) {
  const nlohmann::json data = page_data(test::read_bytes(pages.dir.file("dance.html")));
  const std::vector<double> beats = data["beats"];
  const std::vector<int> in_phrase = data["beat_in_phrase"];
  ASSERT_EQ(in_phrase.size(), beats.size());
  EXPECT_GT(pages.page(0)["phrase_starts"].get<int>(), 0);
  std::vector<int> seen;
  for (const auto& s : pages.page(0)["samples"]) {
    const double t = s["time"];
    const size_t after = size_t(std::upper_bound(beats.begin(), beats.end(), t) - beats.begin());
    const int want = after == 0 ? 0 : in_phrase[after - 1] + 1;
    EXPECT_EQ(s["count"].get<int>(), want) << "at " << t << " s";
    EXPECT_EQ(s["shown"].get<std::string>(), want ? std::to_string(want) : "") << "at " << t << " s";
    seen.push_back(want);
  }
  std::printf("[chromium] counts at the sampled times:");
  for (int c : seen) std::printf(" %d", c);
  std::printf("\n");
  EXPECT_GT(*std::max_element(seen.begin(), seen.end()), 1);
}

void play_button_runs_the_dance_on_the_songs_clock_at_half_speed(const Pages& pages) {
  const nlohmann::json& played = pages.page(0)["played"];
  // 0.7 s of wall time at 0.5× (picked in the speed menu): the song moved about 0.35 s
  // (plus the click's latency, ~0.1 s measured at 1×), not the 0.7 s or more of 1×.
  const double t = played["time"];
  EXPECT_EQ(played["speed"].get<double>(), 0.5);
  EXPECT_GT(t, 0.15) << "the song did not play";
  EXPECT_LT(t, 0.65) << "the song did not play at half speed";
  const double err = bone_error(pages.page(0), played["positions"], 0, pages.dance, t);
  std::printf("[chromium] 0.7 s of playback at 0.5x: the song at %.3f s, bones within %.2e m of FK there\n", t, err);
  EXPECT_LT(err, 1e-3);
}

void audio_duration_is_the_songs(const Pages& pages) {
  const double duration = pages.page(0)["duration"];
  std::printf("[chromium] audio element %.4f s, song %.4f s\n", duration, pages.song_seconds);
  // Chromium reports the Vorbis stream 256 samples (11.6 ms at 22.05 kHz) longer than the
  // samples in it (libsndfile reads the same stream back at the song's length, player_test);
  // the tolerance is well under one 30 fps frame.
  EXPECT_NEAR(duration, pages.song_seconds, 0.02);
  EXPECT_NEAR(pages.page(1)["duration"].get<double>(), pages.song_seconds, 0.02);
}

void compare_stands_two_labelled_dancers_apart(const Pages& pages) {
  const nlohmann::json& p = pages.page(1);
  ASSERT_EQ(p["dancers"].size(), 2u);
  EXPECT_EQ(p["dancers"][0]["label"], "dance");
  EXPECT_EQ(p["dancers"][1]["label"], "second");
  EXPECT_GT(p["dancers"][1]["offset"][0].get<double>() - p["dancers"][0]["offset"][0].get<double>(), 1.0);
  double worst = 0;
  for (const auto& s : p["samples"]) {
    worst = std::max(worst, bone_error(p, s["positions"], 0, pages.dance, s["time"]));
    worst = std::max(worst, bone_error(p, s["positions"], 1, pages.second, s["time"]));
  }
  std::printf("[chromium] compare.html: both dancers within %.2e m of FK\n", worst);
  EXPECT_LT(worst, 1e-3);
}

// The body's left side is red and its right side blue (body_mesh.hpp); the floor and the sky
// are grey. In the screenshot the character stands in the middle of the view, feet on the
// floor: red and blue pixels there, none near the left and right edges.
void screenshot_shows_the_character_on_the_floor(const Pages& pages) {
  const Image shot = decode_png(test::read_bytes(pages.dir.file("shot.png")));
  const int view_h = shot.height - 64;  // the control bar is 64 px high
  auto count = [&](int x0, int x1, int y0, int y1) {
    int red = 0, blue = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint8_t* c = &shot.rgb[3 * (size_t(y) * shot.width + x)];
        red += c[0] > c[1] + 50 && c[0] > c[2] + 50;
        blue += c[2] > c[0] + 50 && c[2] > c[1] + 20;
      }
    return std::pair{red, blue};
  };
  const auto [red, blue] = count(shot.width * 35 / 100, shot.width * 65 / 100, view_h * 10 / 100, view_h * 95 / 100);
  const auto [red_edge, blue_edge] = count(0, shot.width * 15 / 100, 0, view_h);
  std::printf("[chromium] screenshot %dx%d: %d red and %d blue pixels in the middle, %d and %d at the edge\n", shot.width,
              shot.height, red, blue, red_edge, blue_edge);
  EXPECT_GT(red, 300);
  EXPECT_GT(blue, 300);
  EXPECT_EQ(red_edge + blue_edge, 0);
  // The feet reach the floor's part of the view (below the horizon, the lower half).
  const auto [red_low, blue_low] = count(shot.width * 35 / 100, shot.width * 65 / 100, view_h / 2, view_h * 95 / 100);
  EXPECT_GT(red_low + blue_low, 100);
}

TEST(PlayerBrowser, PagesPlayInChromium) {
  const std::unique_ptr<Pages> pages = make_pages();
  loads_without_errors_or_network(*pages);
  bones_match_forward_kinematics_after_seeking(*pages);
  count_is_the_beats_place_in_its_phrase(*pages);
  play_button_runs_the_dance_on_the_songs_clock_at_half_speed(*pages);
  audio_duration_is_the_songs(*pages);
  compare_stands_two_labelled_dancers_apart(*pages);
  screenshot_shows_the_character_on_the_floor(*pages);
}

}  // namespace
}  // namespace dancenet::exporter
