// export_motion dispatches by extension to the right writer, and the model's curve form
// (motion::CurveFit) reaches the glTF file through tracks_from_curves.
#include "dancenet/export/export.hpp"

#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"
#include "export/export_test_util.hpp"
#include "export/gltf_eval.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dancenet::exporter {
namespace {

using namespace testing;
namespace fs = std::filesystem;

std::string head(const std::string& path, size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), n);
  s.resize(in.gcount());
  return s;
}

TEST(ExportMotion, TheExtensionPicksTheFormat) {
  const auto m = smooth_motion(30, 30, 31);
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  for (const char* name : {"a.glb", "b.GLTF", "c.bvh", "d.json", "e.png", "g.fbx"}) export_motion(dir + "/" + name, m);
  EXPECT_EQ(head(dir + "/a.glb", 4), "glTF");
  EXPECT_EQ(head(dir + "/b.GLTF", 1), "{");
  EXPECT_TRUE(fs::exists(dir + "/b.bin"));
  EXPECT_EQ(head(dir + "/c.bvh", 9), "HIERARCHY");
  EXPECT_EQ(head(dir + "/e.png", 4), "\x89PNG");
  EXPECT_EQ(head(dir + "/g.fbx", 18), "Kaydara FBX Binary");
  // The BVH and JSON writers are the motion module's: they read back as the same motion.
  for (const char* name : {"c.bvh", "d.json"}) {
    const auto back = motion::read_motion(dir + "/" + name);
    ASSERT_EQ(back.frames(), m.frames()) << name;
    EXPECT_LT((back.root_positions[7] - m.root_positions[7]).norm(), 1e-3) << name;
  }
  try {
    export_motion(dir + "/f.usd", m);
    ADD_FAILURE() << "no error for .usd";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(".glb, .gltf, .fbx, .bvh, .json, .png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/f.usd"));
}

TEST(ExportMotion, FittedCurvesExportAsCubicSplinesThatMatchTheirMotion) {
  const auto source = smooth_motion(121, 30, 32);
  const auto poses = motion::to_pose_vectors(source);
  const auto keys = motion::key_frames({0.0, 0.5, 1.1, 1.6, 2.2, 2.8, 3.4, 4.0}, 30, source.frames());
  const auto fit = motion::fit_curves(poses, 30, keys, motion::FitMethod::kLeastSquares);
  const auto m = motion::curves_to_motion(fit, source.skeleton, 30);
  const auto tracks = tracks_from_curves(fit, m.skeleton.joints());
  ExportOptions opt;
  opt.gltf.sampling = Sampling::curves;
  opt.gltf.tracks = &tracks;
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  export_motion(path, m, opt);
  const auto g = load_gltf(path);
  double worst_t = 0, worst_r = 0;
  for (const auto& ch : g.animations[0].channels) {
    const auto& s = g.animations[0].samplers[ch.sampler];
    EXPECT_EQ(s.interpolation, "CUBICSPLINE");
    for (int t = 0; t < m.frames(); ++t) {
      const double time = t / 30.0;
      if (ch.target_path == "translation") {
        worst_t = std::max(worst_t, (sample(g, s, false, time) - m.root_positions[t].cast<double>()).cwiseAbs().maxCoeff());
      } else {
        const Eigen::Vector4d q = sample(g, s, true, time), want = m.rotation(t, ch.target_node).coeffs().cast<double>();
        worst_r = std::max(worst_r, std::min((q - want).cwiseAbs().maxCoeff(), (q + want).cwiseAbs().maxCoeff()));
      }
    }
  }
  EXPECT_LT(worst_t, 1e-4);
  EXPECT_LT(worst_r, 1e-4);
  EXPECT_THROW(tracks_from_curves(fit, m.skeleton.joints() - 1), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::exporter
