// FBX export: the binary container round-trips and refuses damage; Euler keys are continuous
// and follow the quaternion curves; our files, read back by the tests' own FBX reader
// (fbx_eval.hpp), play the motion at every frame (`linear`) and the Hermite tracks between
// keys (`curves`); their node tree has what Blender's own FBX export of a skinned, animated
// armature has (tests/fixtures/export/blender_armature.fbx); bad input is one clear error.
#include "dancenet/export/euler_keys.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/export/fbx.hpp"
#include "dancenet/export/fbx_binary.hpp"
#include "dancenet/motion/formats.hpp"

#include "export/consumer_util.hpp"
#include "export/export_test_util.hpp"
#include "export/fbx_eval.hpp"

#include "common/files.hpp"
#include "common/mutation_fuzz.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>

namespace dancenet::exporter {
namespace {

using namespace testing;

TEST(FbxBinary, EveryPropertyTypeRoundTrips) {
  fbx::Node root;
  fbx::Node& n = root.add("Thing");
  std::vector<double> many(500);
  for (size_t i = 0; i < many.size(); ++i) many[i] = std::sin(double(i));  // compressed (> 128 bytes)
  n.properties = {true, std::int16_t(-7), std::int32_t(123456), std::int64_t(-46186158000LL), 1.5f, 2.25,
                  std::string("a\0\1b", 4), fbx::Raw{"\x01\x02"}, fbx::BoolArray{{1, 0, 1}},
                  std::vector<std::int32_t>{1, -2, 3}, std::vector<std::int64_t>{5, 6}, std::vector<float>{0.5f}, many};
  n.add("Child").add("Grandchild").properties = {std::string("x")};
  n.add("Empty");
  root.add("Second").properties = {std::int32_t(2)};
  for (std::uint32_t version : {7400u, 7500u}) {
    const fbx::Document d = fbx::decode(fbx::encode(root, version), "mem");
    EXPECT_EQ(d.version, version);
    ASSERT_EQ(d.root.children.size(), 2u);
    const fbx::Node& back = d.root.children[0];
    const fbx::Node& n = root.children[0];  // (the reference above moved when "Second" was added)
    EXPECT_EQ(back.name, "Thing");
    ASSERT_EQ(back.properties.size(), n.properties.size());
    for (size_t i = 0; i < n.properties.size(); ++i) EXPECT_TRUE(back.properties[i] == n.properties[i]) << "property " << i;
    ASSERT_EQ(back.children.size(), 2u);
    EXPECT_EQ(back.children[0].children[0].name, "Grandchild");
    EXPECT_EQ(back.children[1].name, "Empty");
    EXPECT_EQ(d.root.children[1].name, "Second");
  }
}

TEST(FbxBinary, DamageIsOneClearError) {
  fbx::Node root;
  root.add("A").properties = {std::vector<double>(100, 1.0)};
  const std::string good = fbx::encode(root);
  auto refused = [](const std::string& bytes, const std::string& want) {
    try {
      fbx::decode(bytes, "x.fbx");
      ADD_FAILURE() << "accepted; wanted: " << want;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("x.fbx: not a readable binary FBX file"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  refused("", "header");
  refused("Kaydara FBX ASCII", "header");
  refused(good.substr(0, 40), "");
  std::string bad_version = good;
  bad_version[25] = 1;
  refused(bad_version, "version");
  std::string bad_type = good;
  bad_type[27 + 12 + 1 + 1] = 'Q';  // header, 3 offsets, name length, "A": the first property type
  refused(bad_type, "unknown property type");
}

TEST(FbxBinary, MutatedFilesNeverCrash) {
  // Our file and Blender's (whose record layout differs: a name running past its record's
  // end once slipped through, found with AddressSanitizer on this corpus).
  const test::TempDir dir;
  write_fbx(dir.file("dance.fbx"), smooth_motion(4, 30, 5));
  const std::string originals[] = {test::read_bytes(dir.file("dance.fbx")),
                                   test::read_bytes(DANCENET_TEST_DATA "/export/blender_armature.fbx")};
  for (unsigned i = 0; i < 2; ++i) {
    test::Mutations m;
    m.seed = 3 + i;
    m.files = 300;
    m.max_edits = 6;
    const test::FuzzOutcome outcome = test::fuzz_mutations(originals[i], dir.file("mutant.fbx"), m,
                                                           [](const std::string& p) { fbx::decode(test::read_bytes(p), p); });
    EXPECT_GT(outcome.rejected, 0);
  }
}

TEST(EulerKeys, ConversionRoundTripsAndStaysContinuous) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d near = Eigen::Vector3d::Zero();
  double worst = 0, largest_step = 0;
  for (int i = 0; i < 2000; ++i) {
    // A rotation turning steadily, through gimbal-adjacent poses and past ±180°.
    const Eigen::Vector3d a(0.01 * i, 1.5 * std::sin(0.003 * i), -0.02 * i);
    const Eigen::Quaterniond q = euler_xyz_to_quaternion(a + 1e-3 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    const Eigen::Vector3d e = quaternion_to_euler_xyz(q, near);
    worst = std::max(worst, std::abs(std::abs(euler_xyz_to_quaternion(e).dot(q)) - 1));
    if (i) largest_step = std::max(largest_step, (e - near).cwiseAbs().maxCoeff());
    near = e;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(largest_step, 0.1);  // no 2π jumps and no flips to the other angle triple
}

TEST(EulerKeys, CubicKeysFollowTheQuaternionCurve) {
  const MotionTracks tracks = random_tracks(3, 6, 0.5, 11);
  for (int j = 0; j < 3; ++j) {
    const EulerKeys k = euler_cubic_keys(tracks.local_rotation[j].data(), 1e-5);
    EXPECT_LE(k.max_error, 1e-5);
    double err = 0;
    for (size_t i = 0; i + 1 < k.times.size(); ++i)
      for (int s = 0; s <= 10; ++s) {
        const double t = k.times[i] + (k.times[i + 1] - k.times[i]) * s / 10.0;
        const auto& q = tracks.local_rotation[j];
        const Eigen::Vector4d want =
            Eigen::Vector4d(q[0].value(t), q[1].value(t), q[2].value(t), q[3].value(t)).normalized();
        Eigen::Vector4d got = euler_xyz_to_quaternion(euler_at(k, int(i), t)).coeffs();
        if (got.dot(want) < 0) got = -got;
        err = std::max(err, (got - want).cwiseAbs().maxCoeff());
      }
    // The tolerance is met at the 7 checked points per segment; between them it may exceed it a little.
    EXPECT_LT(err, 2e-5) << "joint " << j;
    EXPECT_GE(k.times.size(), tracks.local_rotation[j][0].knots());
  }
}

// Joint world positions (m, our frame) of an FBX scene at t, in skeleton order.
std::vector<Eigen::Vector3d> fbx_positions(const FbxScene& scene, const motion::Skeleton& s, double t) {
  std::vector<Eigen::Vector3d> p;
  for (int j = 0; j < s.joints(); ++j) {
    const FbxModel* m = scene.model(s.names[j]);
    if (!m) throw std::runtime_error("no model " + s.names[j]);
    p.push_back(scene.world(*m, t).translation() * scene.unit_scale / 100);
  }
  return p;
}

double position_error(const FbxScene& scene, const motion::Skeleton& s, const Pose& want, double t) {
  const auto got = fbx_positions(scene, s, t);
  double e = 0;
  for (int j = 0; j < s.joints(); ++j) e = std::max(e, (got[j] - want.positions[j].cast<double>()).norm());
  return e;
}

TEST(FbxExport, LinearFilePlaysTheMotionAtEveryFrame) {
  const motion::Motion m = smooth_motion(61, 30, 21, 1.2f);
  const test::TempDir dir;
  write_fbx(dir.file("dance.fbx"), m);
  const FbxScene scene = read_fbx_scene(dir.file("dance.fbx"));
  EXPECT_EQ(scene.unit_scale, 1.0);  // centimetres
  EXPECT_EQ(scene.up_axis, 1);
  double err = 0;
  for (int k = 0; k < m.frames(); ++k) err = std::max(err, position_error(scene, m.skeleton, motion_pose(m, k / 30.0), k / 30.0));
  std::printf("[fbx] linear: joints within %.2e m of our forward kinematics at all %d frames\n", err, m.frames());
  EXPECT_LT(err, 1e-4);
  // Parents and rest offsets as the skeleton has them.
  for (int j = 1; j < m.skeleton.joints(); ++j) {
    const FbxModel* model = scene.model(m.skeleton.names[j]);
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->type, "LimbNode");
    EXPECT_EQ(scene.models.at(model->parent).name, m.skeleton.names[m.skeleton.parents[j]]);
    EXPECT_LT((model->translation - m.skeleton.offsets[j].cast<double>() * 100).norm(), 1e-4);
  }
}

TEST(FbxExport, CurvesFileFollowsTheHermiteTracksBetweenKeys) {
  const CurvesDance dance(8, 0.5, 62);
  const test::TempDir dir;
  write_fbx(dir.file("curves.fbx"), dance.motion, dance.options);
  const FbxScene scene = read_fbx_scene(dir.file("curves.fbx"));
  const auto& s = dance.motion.skeleton;
  double err = 0;
  int times = 0;
  for (double t = 0.0123; t < 4.0; t += 0.0173, ++times)
    err = std::max(err, position_error(scene, s, track_pose(s, dance.tracks, t), t));
  // Keys: the pelvis translation sits exactly at its components' knots; rotation keys at
  // least at each joint's knots, more where the Euler cubics needed halving.
  auto knot_union = [](const HermiteTrack* tracks, int n) {
    std::set<double> all;
    for (int c = 0; c < n; ++c) all.insert(tracks[c].times.begin(), tracks[c].times.end());
    return all.size();
  };
  size_t rotation_keys = 0, knots = 0;
  for (int j = 0; j < s.joints(); ++j) {
    const size_t keys = scene.model(s.names[j])->r[0]->times.size(), joint_knots = knot_union(dance.tracks.local_rotation[j].data(), 4);
    EXPECT_GE(keys, joint_knots) << s.names[j];
    rotation_keys += keys, knots += joint_knots;
  }
  const FbxCurve& tx = *scene.model(s.names[0])->t[0];
  EXPECT_EQ(tx.times.size(), knot_union(dance.tracks.root_position.data(), 3));
  EXPECT_EQ(tx.flags[0], 0x8 | 0x400 | 0x800);
  std::printf("[fbx] curves: joints within %.2e m of the Hermite tracks at %d times between keys; %zu rotation keys "
              "for %zu knots\n", err, times, rotation_keys, knots);
  EXPECT_LT(err, 1e-4);
}

// Node kinds: "Objects/Model:LimbNode", "Objects/Deformer:Cluster/TransformLink", ... with
// each child's property type letters, and connection patterns "OO Model:LimbNode →
// Model:LimbNode", "OP AnimationCurve → AnimationCurveNode d|X".
std::set<std::string> kinds(const fbx::Document& d) {
  std::set<std::string> out;
  std::map<std::int64_t, std::string> kind_of = {{0, "root"}};
  auto letters = [](const fbx::Node& n) {
    std::string l;
    for (const auto& p : n.properties) l += "CYILFDSRbilfd"[p.index()];
    return l;
  };
  for (const auto& top : d.root.children) out.insert(top.name);
  for (const auto& o : d.root.find("Objects")->children) {
    const std::string kind = o.name + ":" + std::get<std::string>(o.properties.at(2));
    kind_of[std::get<std::int64_t>(o.properties[0])] = kind;
    out.insert("Objects/" + kind);
    for (const auto& c : o.children)
      if (c.name != "Properties70") out.insert("Objects/" + kind + "/" + c.name + " " + letters(c));
  }
  for (const auto& c : d.root.find("Connections")->children) {
    const std::string type = std::get<std::string>(c.properties[0]);
    std::string pattern = type + " " + kind_of[std::get<std::int64_t>(c.properties[1])] + " -> " +
                          kind_of[std::get<std::int64_t>(c.properties[2])];
    if (type == "OP") pattern += " " + std::get<std::string>(c.properties[3]);
    out.insert(pattern);
  }
  return out;
}

TEST(FbxExport, NodeTreeHasWhatBlendersOwnExportHas) {
  // Blender's io_scene_fbx writing a skinned, animated armature (made by the script beside it).
  const std::string reference = DANCENET_TEST_DATA "/export/blender_armature.fbx";
  const std::set<std::string> theirs = kinds(fbx::decode(test::read_bytes(reference), reference));
  const CurvesDance dance(2, 0.5, 3);
  const test::TempDir dir;
  write_fbx(dir.file("curves.fbx"), dance.motion, dance.options);
  const std::set<std::string> ours = kinds(fbx::decode(test::read_bytes(dir.file("curves.fbx")), "ours"));
  // What Blender has and a skinned, animated skeleton needs; Blender's extras (its armature's
  // Null model, an empty "Model:Null", UV and smoothing layers, BlendShape-free
  // "AnimationCurveNode" defaults, Takes' Blender names) are not required.
  const char* required[] = {
      "FBXHeaderExtension", "GlobalSettings", "Documents", "Definitions", "Objects", "Connections", "Takes",
      "Objects/NodeAttribute:LimbNode", "Objects/Model:LimbNode", "Objects/Model:Mesh", "Objects/Geometry:Mesh",
      "Objects/Geometry:Mesh/Vertices d", "Objects/Geometry:Mesh/PolygonVertexIndex i",
      "Objects/Geometry:Mesh/LayerElementNormal I", "Objects/Geometry:Mesh/Layer I", "Objects/Deformer:Skin",
      "Objects/Deformer:Cluster", "Objects/Deformer:Cluster/Indexes i", "Objects/Deformer:Cluster/Weights d",
      "Objects/Deformer:Cluster/Transform d", "Objects/Deformer:Cluster/TransformLink d", "Objects/Pose:BindPose",
      "Objects/Pose:BindPose/Type S", "Objects/Pose:BindPose/NbPoseNodes I", "Objects/Pose:BindPose/PoseNode ",
      "Objects/AnimationStack:", "Objects/AnimationLayer:", "Objects/AnimationCurveNode:", "Objects/AnimationCurve:",
      "Objects/AnimationCurve:/KeyTime l", "Objects/AnimationCurve:/KeyValueFloat f",
      "Objects/AnimationCurve:/KeyAttrFlags i", "Objects/AnimationCurve:/KeyAttrDataFloat f",
      "Objects/AnimationCurve:/KeyAttrRefCount i", "Objects/AnimationCurve:/KeyVer I", "Objects/AnimationCurve:/Default D",
      "OO NodeAttribute:LimbNode -> Model:LimbNode", "OO Model:LimbNode -> Model:LimbNode",
      "OO Geometry:Mesh -> Model:Mesh", "OO Deformer:Skin -> Geometry:Mesh", "OO Deformer:Cluster -> Deformer:Skin",
      "OO Model:LimbNode -> Deformer:Cluster", "OO AnimationLayer: -> AnimationStack:",
      "OO AnimationCurveNode: -> AnimationLayer:", "OP AnimationCurveNode: -> Model:LimbNode Lcl Rotation",
      "OP AnimationCurveNode: -> Model:LimbNode Lcl Translation", "OP AnimationCurve: -> AnimationCurveNode: d|X",
      "OP AnimationCurve: -> AnimationCurveNode: d|Y", "OP AnimationCurve: -> AnimationCurveNode: d|Z"};
  for (const char* k : required) {
    EXPECT_TRUE(theirs.count(k)) << "Blender's export has no '" << k << "': the reference changed?";
    EXPECT_TRUE(ours.count(k)) << "our file has no '" << k << "'";
  }
  // And every kind of object or child element we write is one Blender writes too (with the
  // same property types), apart from what Blender never writes.
  const std::set<std::string> ours_only_allowed = {
      "Objects/Model:LimbNode", "OO Model:LimbNode -> root", "OO Model:Mesh -> root",
      "Objects/Material:", "OO Material: -> Model:Mesh"};
  for (const std::string& k : ours)
    if (k.rfind("Objects/", 0) == 0 || k.rfind("O", 0) == 0) {
      EXPECT_TRUE(theirs.count(k) || ours_only_allowed.count(k) || k.find("Material") != std::string::npos)
          << "we write '" << k << "', Blender's export has no such thing";
    }
}

TEST(FbxExport, ExportDispatchWritesFbxOfBothSamplings) {
  const CurvesDance dance(2, 0.5, 8);
  const test::TempDir dir;
  ExportOptions o;
  o.gltf = dance.options;
  export_motion(dir.file("a.FBX"), dance.motion, o);
  EXPECT_GT(read_fbx_scene(dir.file("a.FBX")).models.size(), 24u);
  o.gltf.sampling = Sampling::linear;
  export_motion(dir.file("b.fbx"), dance.motion, o);
  EXPECT_EQ(read_fbx_scene(dir.file("b.fbx")).model("Pelvis")->t[0]->flags[0], 0x4);
}

TEST(FbxExport, BadInputIsOneClearErrorAndNothingIsWritten) {
  const test::TempDir dir;
  motion::Motion m = smooth_motion(5, 30, 2);
  auto refused = [&](const std::string& path, const motion::Motion& mm, const GltfOptions& o, const std::string& want) {
    try {
      write_fbx(path, mm, o);
      ADD_FAILURE() << "wrote " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << path;
  };
  refused(dir.file("no/such/x.fbx"), m, {}, "does not exist");
  refused(dir.file("x.glb"), m, {}, "ends in .fbx");
  GltfOptions curves;
  curves.sampling = Sampling::curves;
  refused(dir.file("x.fbx"), m, curves, "needs the motion's Hermite tracks");
  motion::Motion nan = m;
  nan.root_positions[2].x() = NAN;
  refused(dir.file("x.fbx"), nan, {}, "FBX export");
  motion::Motion empty = m;
  empty.root_positions.clear();
  empty.local_rotations.clear();
  refused(dir.file("x.fbx"), empty, {}, "FBX export");
  const CurvesDance other(2, 0.5, 9);
  GltfOptions wrong = other.options;
  refused(dir.file("x.fbx"), m, wrong, "differs from the motion");
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace dancenet::exporter
