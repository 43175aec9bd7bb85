// AIST++ pickles (fixtures from tools/make_pkl_fixtures.py): protocols 2–4, float32/64,
// T×72 and T×24×3, Fortran order and big-endian data, errors and a bounded mutation fuzz.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "test_util.hpp"

#include "common/files.hpp"
#include "common/mutation_fuzz.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace dancenet::motion {
namespace {

const std::string kDir = std::string(DANCENET_TEST_DATA) + "/motion/";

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

// read_aistpp refuses the file with one line that names it and says `problem`.
::testing::AssertionResult refused(const std::string& path, const std::string& problem) {
  return test::throws_one_clear_line([&] { read_aistpp(path); }, path, problem);
}

TEST(Aistpp, BadFilesGiveOneLineErrorsNamingTheFile) {
  const test::TempDir dir;
  const std::string good = test::read_bytes(kDir + "aistpp_p4_joints.pkl");
  EXPECT_TRUE(refused(dir.write("trunc.pkl", good.substr(0, good.size() / 2)), "truncated"));
  EXPECT_TRUE(refused(dir.write("empty.pkl", ""), "empty"));
  // A pickle that would run code: os.system("true").
  static const char evil[] = "\x80\x02" "cos\nsystem\nX\x04\x00\x00\x00true\x85R.";
  EXPECT_TRUE(refused(dir.write("evil.pkl", std::string(evil, sizeof evil - 1)), "refusing to call 'os.system'"));
  // Renaming the poses key makes the file inconsistent with AIST++.
  std::string renamed = good;
  renamed.replace(renamed.find("smpl_poses"), 10, "smpl_posez");
  EXPECT_TRUE(refused(dir.write("nokey.pkl", renamed), "missing 'smpl_poses'"));
  // A plain list instead of a dict.
  static const char list[] = "\x80\x02]q\x00.";
  EXPECT_TRUE(refused(dir.write("list.pkl", std::string(list, sizeof list - 1)), "does not hold a dict"));
  EXPECT_TRUE(refused(kDir + "absent.pkl", "cannot open"));
}

TEST(Aistpp, RandomMutationsNeverCrash) {
  const test::TempDir dir;
  test::Mutations m;
  m.seed = 99;
  m.files = 600;
  m.alphabet = "(.tRb}]qhs\x80\x85";  // pickle opcodes
  const test::FuzzOutcome outcome =
      test::fuzz_mutations(test::read_bytes(kDir + "aistpp_p2.pkl"), dir.file("fuzz.pkl"), m,
                           [](const std::string& p) { validate_motion(read_aistpp(p), p); });
  EXPECT_GT(outcome.rejected, 0);  // the mutations do reach the error paths
}

}  // namespace
}  // namespace dancenet::motion
