// The nearest-style check: distances, key poses at beats, the nearest style, the accuracy
// of a set of labelled dances, the vocabulary reader's errors, and the synthetic vocabulary
// recognising its own dances.
#include "dancenet/synth/dataset.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/eval/style.hpp"
#include "eval/test_motions.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dancenet::eval {
namespace {

JointRotations rest() { return JointRotations(24, Eigen::Quaterniond::Identity()); }

// The rest pose with joint j bent by `deg` about x.
JointRotations bent(int j, double deg) {
  JointRotations p = rest();
  p[j] = Eigen::Quaterniond(Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitX()));
  return p;
}

TEST(Style, DistanceIsTheMeanJointAngleAndIgnoresQuaternionSign) {
  EXPECT_NEAR(pose_distance_deg(rest(), bent(5, 48)), 2.0, 1e-9);  // 48° on 1 of 24 joints
  JointRotations flipped = bent(5, 48);
  flipped[5].coeffs() *= -1;
  EXPECT_NEAR(pose_distance_deg(bent(5, 48), flipped), 0.0, 1e-6);
}

TEST(Style, KeyPosesAreTheFramesAtTheBeatsAndTheNearestStyleWins) {
  Sequence s = testing::static_pose(60);
  for (int t = 0; t < 60; ++t)
    for (int j = 0; j < 24; ++j) s.parameters(t, 7 * j + 6) = 1.0;  // identity rotations
  // Frame 30 bends joint 16 by 60°; beats at 0.5 s (frame 15), 1.0 s (frame 30) and one
  // outside the dance.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitX()));
  s.parameters.block<1, 4>(30, 7 * 16 + 3) << q.x(), q.y(), q.z(), q.w();
  s.beats = {0.5, 1.0, 9.0};
  const auto keys = key_poses_at_beats(s);
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_NEAR(pose_distance_deg(keys[1], bent(16, 60)), 0.0, 1e-6);

  StyleVocabulary v;
  v.styles["still"] = {rest()};
  v.styles["arm"] = {bent(16, 60), bent(17, 60)};
  std::map<std::string, double> means;
  EXPECT_EQ(nearest_style({bent(16, 55), bent(17, 70)}, v, &means), "arm");
  EXPECT_NEAR(means["arm"], (5.0 + 10.0) / 24 / 2, 1e-6);
  EXPECT_NEAR(pose_distance_deg(keys[0], rest()), 0.0, 1e-6);
  EXPECT_THROW(nearest_style({}, v), std::runtime_error);
  s.parameters.resize(0, 0);
  EXPECT_THROW(key_poses_at_beats(s), std::runtime_error);
}

// A 2-second dance holding `pose` on every frame, with beats at 0.5, 1.0 and 1.5 s.
Sequence holding(const JointRotations& pose, const std::string& name) {
  Sequence s = testing::static_pose(60);
  s.name = name;
  for (int t = 0; t < 60; ++t)
    for (int j = 0; j < 24; ++j) s.parameters.block<1, 4>(t, 7 * j + 3) << pose[j].x(), pose[j].y(), pose[j].z(), pose[j].w();
  s.beats = {0.5, 1.0, 1.5};
  return s;
}

TEST(Style, AccuracyIsTheShareOfDancesNearestTheirOwnLabel) {
  StyleVocabulary v;
  v.styles["still"] = {rest()};
  v.styles["arm"] = {bent(16, 60), bent(17, 60)};
  // Nearest styles: still, arm, arm, still.
  const std::vector<Sequence> dances = {holding(rest(), "a"), holding(bent(16, 50), "b"), holding(bent(17, 65), "c"),
                                        holding(bent(16, 20), "d")};
  EXPECT_DOUBLE_EQ(style_accuracy(dances, {"still", "arm", "arm", "still"}, v), 1.0);
  EXPECT_DOUBLE_EQ(style_accuracy(dances, {"arm", "still", "still", "arm"}, v), 0.0);
  // Each dance against its own label, not the first one's nor the majority's.
  EXPECT_DOUBLE_EQ(style_accuracy(dances, {"still", "arm", "still", "still"}, v), 0.75);
  EXPECT_DOUBLE_EQ(style_accuracy(dances, {"arm", "arm", "arm", "arm"}, v), 0.5);
  EXPECT_DOUBLE_EQ(style_accuracy({dances[1]}, {"arm"}, v), 1.0);

  EXPECT_THROW(style_accuracy({}, {}, v), std::runtime_error);
  EXPECT_THROW(style_accuracy(dances, {"still", "arm"}, v), std::runtime_error);
  EXPECT_TRUE(test::throws_one_clear_line([&] { style_accuracy(dances, {"still", "arm", "salsa", "still"}, v); },
                                          "'salsa'", "does not list"));
  Sequence no_beats = dances[0];
  no_beats.beats = {9.0};  // outside the dance: no key poses
  EXPECT_THROW(style_accuracy({no_beats}, {"still"}, v), std::runtime_error);
}

TEST(Style, BadVocabulariesGiveOneClearError) {
  const test::TempDir dir;
  const std::string quat24 = [] {
    std::string r = "[";
    for (int j = 0; j < 24; ++j) r += std::string(j ? "," : "") + "[0,0,0,1]";
    return r + "]";
  }();
  EXPECT_EQ(read_style_vocabulary(dir.write("ok.json", R"({"styles":{"a":{"moves":[{"local_rotations":)" + quat24 + "}]}}}"))
                .styles.at("a")
                .size(),
            1u);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"notjson.json", "{"},
           {"nostyles.json", R"({"x":1})"},
           {"nomoves.json", R"({"styles":{"a":{"moves":[]}}})"},
           {"short.json", R"({"styles":{"a":{"moves":[{"local_rotations":[[0,0,0,1]]}]}}})"},
           {"notunit.json", R"({"styles":{"a":{"moves":[{"local_rotations":)" +
                                std::string(quat24).replace(1, 9, "[0,0,0,2]") + "}]}}}"}}) {
    const std::string path = dir.write(name, text);
    EXPECT_TRUE(test::throws_one_clear_line([&] { read_style_vocabulary(path); }, path));
  }
  EXPECT_THROW(read_style_vocabulary(dir.file("missing.json")), std::runtime_error);
}

TEST(Style, TheSyntheticVocabularyRecognisesTheSyntheticDances) {
  // Ground truth must pass the check it is compared with: the dances (their key poses at the
  // true beats) come out nearest their own style's vocabulary far more often than chance
  // (1 in 6). Styles share moves (real capture suits several), so not every song does.
  const test::TempDir tmp;
  const std::string dir = tmp.file("synth");
  synth::SynthOptions o;
  o.songs = 12;
  o.seconds = 10;
  o.seed = 3;
  synth::write_synth_dataset(dir, o);
  const StyleVocabulary v = read_style_vocabulary(dir + "/vocabulary.json");
  EXPECT_EQ(v.styles.size(), 6u);
  int right = 0;
  for (int i = 0; i < o.songs; ++i) {
    const synth::SynthSong song = synth::make_synth_song(o, i);
    Sequence s = sequence_from_motion(song.dances[0].motion, song.id);
    s.beats = song.plan.beats;
    const std::string got = nearest_style(key_poses_at_beats(s), v);
    std::printf("%s (%s): nearest %s\n", song.id.c_str(), synth::style_name(song.plan.style), got.c_str());
    right += got == synth::style_name(song.plan.style);
  }
  EXPECT_GE(right, 10) << right << " of " << o.songs;  // measured 11 of 12
}

}  // namespace
}  // namespace dancenet::eval
