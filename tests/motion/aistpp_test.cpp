// AIST++ pickles (fixtures from tools/make_pkl_fixtures.py): protocols 2–4, float32/64,
// T×72 and T×24×3, Fortran order and big-endian data, errors and a bounded mutation fuzz.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <random>
#include <sstream>

namespace dancenet::motion {
namespace {

const std::string kDir = std::string(DANCENET_TEST_DATA) + "/motion/";

std::string read_all(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string write_bytes(const std::string& name, const std::string& bytes) {
  const std::string p = testing::temp_dir() + "/" + name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

TEST(Aistpp, EveryProtocolAndLayoutReadsTheSameMotion) {
  const auto expected = nlohmann::json::parse(std::ifstream(kDir + "aistpp_expected.json"));
  const int T = expected["frames"];
  for (const char* f : {"aistpp_p2.pkl", "aistpp_p3_f32.pkl", "aistpp_p4_joints.pkl", "aistpp_fortran_be.pkl", "aistpp_p5.pkl",
                        "aistpp_p5_fortran.pkl"}) {
    SCOPED_TRACE(f);
    const Motion m = read_motion(kDir + f);
    ASSERT_EQ(m.frames(), T);
    EXPECT_EQ(m.fps, 60.0f);
    EXPECT_EQ(m.skeleton.joints(), 24);
    const float tol = std::string(f).find("f32") != std::string::npos ? 1e-6f : 1e-7f;
    for (int t = 0; t < T; ++t) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.root_positions[t][k], expected["positions"][t][k].get<double>(), tol);
      for (int j = 0; j < 24; ++j) {
        const auto& p = expected["poses"][t];
        const Eigen::Vector3f aa(p[3 * j].get<float>(), p[3 * j + 1].get<float>(), p[3 * j + 2].get<float>());
        EXPECT_LT(angle_between(m.rotation(t, j), from_axis_angle(aa)), 1e-5f);
      }
    }
  }
}

TEST(Aistpp, MusicIsNamedByTheFifthField) {
  EXPECT_EQ(aistpp_music_name("gBR_sBM_cAll_d04_mBR0_ch01"), "mBR0.wav");
  EXPECT_EQ(aistpp_music_name("/data/aist/motions/gJB_sFM_cAll_d09_mJB5_ch10.pkl"), "mJB5.wav");
  EXPECT_THROW(aistpp_music_name("dance_01.pkl"), std::runtime_error);
}

TEST(Aistpp, BadFilesGiveOneLineErrorsNamingTheFile) {
  const std::string good = read_all(kDir + "aistpp_p4_joints.pkl");
  auto expect_error = [](const std::string& path, const std::string& needle) {
    try {
      read_aistpp(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  };
  expect_error(write_bytes("trunc.pkl", good.substr(0, good.size() / 2)), "truncated");
  expect_error(write_bytes("empty.pkl", ""), "empty");
  // A pickle that would run code: os.system("true").
  static const char evil[] = "\x80\x02" "cos\nsystem\nX\x04\x00\x00\x00true\x85R.";
  expect_error(write_bytes("evil.pkl", std::string(evil, sizeof evil - 1)), "refusing to call 'os.system'");
  // Renaming the poses key makes the file inconsistent with AIST++.
  std::string renamed = good;
  renamed.replace(renamed.find("smpl_poses"), 10, "smpl_posez");
  expect_error(write_bytes("nokey.pkl", renamed), "missing 'smpl_poses'");
  // A plain list instead of a dict.
  static const char list[] = "\x80\x02]q\x00.";
  expect_error(write_bytes("list.pkl", std::string(list, sizeof list - 1)), "does not hold a dict");
  expect_error(kDir + "absent.pkl", "cannot open");
}

TEST(Aistpp, RandomMutationsNeverCrash) {
  const std::string seed = read_all(kDir + "aistpp_p2.pkl");
  std::mt19937 rng(99);
  int accepted = 0;
  for (int it = 0; it < 600; ++it) {
    std::string s = seed;
    const int edits = 1 + rng() % 4;
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0: s[at] = static_cast<char>(rng()); break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        case 2: s.insert(at, 1, static_cast<char>(rng())); break;
        default: s[at] = "(.tRb}]qhs\x80\x85"[rng() % 12]; break;
      }
      if (s.empty()) s.assign(1, '.');
    }
    const std::string p = write_bytes("fuzz.pkl", s);
    try {
      const Motion m = read_aistpp(p);
      validate_motion(m, p);
      ++accepted;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
  EXPECT_LT(accepted, 600);
}

}  // namespace
}  // namespace dancenet::motion
