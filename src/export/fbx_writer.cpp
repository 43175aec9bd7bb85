// The FBX scene of a dance (fbx.hpp): skeleton, skinned body, bind pose and animation as
// FBX 7.4 objects and connections, encoded by fbx_binary.hpp and written atomically.
#include "dancenet/export/fbx.hpp"

#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/euler_keys.hpp"
#include "dancenet/export/fbx_binary.hpp"
#include "motion_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <tuple>

namespace dancenet::exporter {
namespace {

using fbx::Node;
using motion::Motion;

constexpr double kCm = 100;  // metres → the file's centimetres
constexpr double kDegrees = 180 / M_PI;
// KeyAttrFlags: interpolation linear / cubic; tangent user (0x400) + generic break (0x800):
// each key's two slopes are the file's, independent of each other.
constexpr std::int32_t kLinear = 0x4, kCubicBroken = 0x8 | 0x400 | 0x800;
// KeyAttrDataFloat's third number: two 16-bit weights (1/3 each: 3333) packed as float bits,
// what the FBX SDK writes; unused, since no key is weighted.
const float kDefaultWeights = [] {
  const std::uint32_t bits = 3333u | (3333u << 16);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}();

std::string object_name(const std::string& name, const char* cls) { return name + std::string("\0\1", 2) + cls; }

// Properties70's P records: name, type, label, flags, values.
class Props {
 public:
  explicit Props(Node& owner) : n_(owner.add("Properties70")) {}
  void add(const char* name, const char* type, const char* label, const char* flags, std::vector<fbx::Property> values) {
    Node& p = n_.add("P");
    p.properties = {std::string(name), std::string(type), std::string(label), std::string(flags)};
    p.properties.insert(p.properties.end(), values.begin(), values.end());
  }
  void integer(const char* name, int v) { add(name, "int", "Integer", "", {std::int32_t(v)}); }
  void enumeration(const char* name, int v) { add(name, "enum", "", "", {std::int32_t(v)}); }
  void boolean(const char* name, bool v) { add(name, "bool", "", "", {std::int32_t(v)}); }
  void number(const char* name, double v) { add(name, "double", "Number", "", {v}); }
  void time(const char* name, std::int64_t v) { add(name, "KTime", "Time", "", {v}); }
  void text(const char* name, const std::string& v) { add(name, "KString", "", "", {v}); }
  void vector(const char* name, const char* type, const Eigen::Vector3d& v, const char* flags = "") {
    add(name, type, "", flags, {v.x(), v.y(), v.z()});
  }

 private:
  Node& n_;
};

std::vector<double> translation_matrix(const Eigen::Vector3d& t) {  // column-major 4×4
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, t.x(), t.y(), t.z(), 1};
}

std::int64_t ticks(double seconds) { return std::llround(seconds * double(kFbxTicksPerSecond)); }

// One channel's keys: a time per key, 3 components each (file units), and for cubic keys
// the slope leaving each key and the slope arriving at the next (per second).
struct Channel {
  std::vector<std::int64_t> times;
  std::array<std::vector<float>, 3> values, out, next_in;
  bool cubic = false;
};

class SceneBuilder {
 public:
  SceneBuilder(const Motion& m, const GltfOptions& o) : m_(m), o_(o), s_(m.skeleton), body_(make_body_mesh(s_)) {}

  Node build() {
    const int J = s_.joints();
    for (int j = 0; j < J; ++j) joint_ids_.push_back(next_id());
    const std::int64_t stack = next_id();
    add_skeleton();
    add_body();
    const std::int64_t stop = add_animation(stack);

    Node root;
    add_header(root);
    add_global_settings(root, stop);
    add_documents(root);
    root.add("References");
    add_definitions(root);
    root.children.push_back(std::move(objects_));
    Node& connections = root.add("Connections");
    for (const auto& [kind, child, parent, property] : connections_) {
      Node& c = connections.add("C");
      c.properties = {kind, child, parent};
      if (!property.empty()) c.properties.push_back(property);
    }
    Node& takes = root.add("Takes");
    takes.add("Current").properties = {std::string("dance")};
    Node& take = takes.add("Take");
    take.properties = {std::string("dance")};
    take.add("FileName").properties = {std::string("dance.tak")};
    take.add("LocalTime").properties = {std::int64_t(0), stop};
    take.add("ReferenceTime").properties = {std::int64_t(0), stop};
    return root;
  }

 private:
  std::int64_t next_id() { return next_id_++; }

  Node& object(const char* kind, std::int64_t id, const std::string& name, const char* cls, const char* sub) {
    Node& n = objects_.add(kind);
    n.properties = {id, object_name(name, cls), std::string(sub)};
    count_[kind]++;
    return n;
  }

  void connect(std::int64_t child, std::int64_t parent, const std::string& property = "") {
    connections_.emplace_back(property.empty() ? "OO" : "OP", child, parent, property);
  }

  void add_header(Node& root) const {
    Node& h = root.add("FBXHeaderExtension");
    h.add("FBXHeaderVersion").properties = {std::int32_t(1003)};
    h.add("FBXVersion").properties = {std::int32_t(fbx::kVersion)};
    h.add("EncryptionType").properties = {std::int32_t(0)};
    Node& stamp = h.add("CreationTimeStamp");
    // A fixed date (as Blender's writer does) keeps the output a function of the dance alone.
    const int date[] = {1000, 1970, 1, 1, 10, 0, 0, 0};
    const char* fields[] = {"Version", "Year", "Month", "Day", "Hour", "Minute", "Second", "Millisecond"};
    for (int i = 0; i < 8; ++i) stamp.add(fields[i]).properties = {std::int32_t(date[i])};
    h.add("Creator").properties = {o_.generator};
    // The FBX SDK's fixed file id and time of files without a real one.
    root.add("FileId").properties = {fbx::Raw{"\x28\xb3\x2a\xeb\xb6\x24\xcc\xc2\xbf\xc8\xb0\x2a\xa9\x2b\xfc\xf1"}};
    root.add("CreationTime").properties = {std::string("1970-01-01 10:00:00:000")};
    root.add("Creator").properties = {o_.generator};
  }

  void add_global_settings(Node& root, std::int64_t stop) const {
    Node& g = root.add("GlobalSettings");
    g.add("Version").properties = {std::int32_t(1000)};
    Props p(g);
    // Y up, Z front, X right: right-handed, ours and Maya's Y-up.
    p.integer("UpAxis", 1), p.integer("UpAxisSign", 1), p.integer("FrontAxis", 2), p.integer("FrontAxisSign", 1);
    p.integer("CoordAxis", 0), p.integer("CoordAxisSign", 1), p.integer("OriginalUpAxis", 1);
    p.integer("OriginalUpAxisSign", 1);
    p.number("UnitScaleFactor", 1), p.number("OriginalUnitScaleFactor", 1);  // centimetres
    p.enumeration("TimeMode", m_.fps == 30 ? 6 : m_.fps == 60 ? 3 : 14);   // 30, 60 fps, or custom
    p.enumeration("TimeProtocol", 2);
    p.enumeration("SnapOnFrameMode", 0);
    p.time("TimeSpanStart", 0), p.time("TimeSpanStop", stop);
    p.number("CustomFrameRate", m_.fps);
  }

  void add_documents(Node& root) {
    Node& docs = root.add("Documents");
    docs.add("Count").properties = {std::int32_t(1)};
    Node& doc = docs.add("Document");
    doc.properties = {next_id(), std::string(""), std::string("Scene")};
    Props p(doc);
    p.add("SourceObject", "object", "", "", {});
    p.text("ActiveAnimStackName", "dance");
    p.text("dancenet_sampling", sampling_name(o_.sampling));
    p.number("dancenet_fps", m_.fps);
    if (!o_.song.empty()) p.text("dancenet_song", o_.song);
    if (o_.tempo_bpm > 0) p.number("dancenet_tempo_bpm", o_.tempo_bpm);
    doc.add("RootNode").properties = {std::int64_t(0)};
  }

  void add_definitions(Node& root) const {
    Node& d = root.add("Definitions");
    d.add("Version").properties = {std::int32_t(100)};
    int total = 1;
    for (const auto& [kind, n] : count_) total += n;
    d.add("Count").properties = {std::int32_t(total)};
    Node& gs = d.add("ObjectType");
    gs.properties = {std::string("GlobalSettings")};
    gs.add("Count").properties = {std::int32_t(1)};
    for (const auto& [kind, n] : count_) {
      Node& t = d.add("ObjectType");
      t.properties = {kind};
      t.add("Count").properties = {std::int32_t(n)};
    }
  }

  void add_skeleton() {
    for (int j = 0; j < s_.joints(); ++j) {
      const std::int64_t attr = next_id();
      Node& a = object("NodeAttribute", attr, s_.names[j], "NodeAttribute", "LimbNode");
      Props(a).number("Size", 10);
      a.add("TypeFlags").properties = {std::string("Skeleton")};

      Node& model = object("Model", joint_ids_[j], s_.names[j], "Model", "LimbNode");
      model.add("Version").properties = {std::int32_t(232)};
      Props p(model);
      p.boolean("RotationActive", true);  // importers apply RotationOrder only with it
      p.enumeration("InheritType", 1);    // RSrs: the usual parent-child composition
      p.enumeration("RotationOrder", 0);  // eEulerXYZ
      p.integer("DefaultAttributeIndex", 0);
      const Eigen::Vector3f rest = j == 0 ? body_.bind_root : s_.offsets[j];
      p.vector("Lcl Translation", "Lcl Translation", rest.cast<double>() * kCm, "A");
      p.vector("Lcl Rotation", "Lcl Rotation", Eigen::Vector3d::Zero(), "A");
      p.vector("Lcl Scaling", "Lcl Scaling", Eigen::Vector3d::Ones(), "A");
      model.add("Shading").properties = {true};
      model.add("Culling").properties = {std::string("CullingOff")};
      connect(attr, joint_ids_[j]);
      connect(joint_ids_[j], s_.parents[j] < 0 ? 0 : joint_ids_[s_.parents[j]]);
    }
  }

  void add_body() {
    const int J = s_.joints();
    const std::int64_t model_id = next_id(), geometry_id = next_id(), skin_id = next_id();
    Node& model = object("Model", model_id, "body", "Model", "Mesh");
    model.add("Version").properties = {std::int32_t(232)};
    Props(model).integer("DefaultAttributeIndex", 0);
    model.add("Shading").properties = {true};
    model.add("Culling").properties = {std::string("CullingOff")};
    connect(model_id, 0);

    std::vector<double> vertices, normals;
    std::vector<std::int32_t> polygons, materials;
    std::vector<std::vector<std::int32_t>> bound(J);  // each joint's vertices
    int base = 0;
    for (size_t part = 0; part < body_.parts.size(); ++part) {
      const BodyPart& bp = body_.parts[part];
      for (size_t v = 0; v < bp.positions.size(); ++v) {
        for (int c = 0; c < 3; ++c) vertices.push_back(double(bp.positions[v][c]) * kCm);
        bound[bp.joints[v]].push_back(base + int(v));
      }
      for (size_t i = 0; i < bp.indices.size(); ++i) {
        const int v = base + int(bp.indices[i]);
        polygons.push_back(i % 3 == 2 ? ~v : v);  // a polygon's last index is stored as −(v + 1)
        for (int c = 0; c < 3; ++c) normals.push_back(bp.normals[bp.indices[i]][c]);
      }
      materials.insert(materials.end(), bp.indices.size() / 3, std::int32_t(part));
      base += int(bp.positions.size());

      const std::int64_t mat_id = next_id();
      static const char* names[] = {"left", "centre", "right"};
      Node& mat = object("Material", mat_id, names[int(bp.side)], "Material", "");
      mat.add("Version").properties = {std::int32_t(102)};
      mat.add("ShadingModel").properties = {std::string("lambert")};
      mat.add("MultiLayer").properties = {std::int32_t(0)};
      const auto rgb = side_colour(bp.side);
      Props(mat).vector("DiffuseColor", "Color", Eigen::Vector3d(rgb[0], rgb[1], rgb[2]), "A");
      connect(mat_id, model_id);
    }

    Node& g = object("Geometry", geometry_id, "body", "Geometry", "Mesh");
    g.add("GeometryVersion").properties = {std::int32_t(124)};
    g.add("Vertices").properties = {vertices};
    g.add("PolygonVertexIndex").properties = {polygons};
    Node& ln = g.add("LayerElementNormal");
    ln.properties = {std::int32_t(0)};
    ln.add("Version").properties = {std::int32_t(101)};
    ln.add("Name").properties = {std::string("")};
    ln.add("MappingInformationType").properties = {std::string("ByPolygonVertex")};
    ln.add("ReferenceInformationType").properties = {std::string("Direct")};
    ln.add("Normals").properties = {normals};
    Node& lm = g.add("LayerElementMaterial");
    lm.properties = {std::int32_t(0)};
    lm.add("Version").properties = {std::int32_t(101)};
    lm.add("Name").properties = {std::string("")};
    lm.add("MappingInformationType").properties = {std::string("ByPolygon")};
    lm.add("ReferenceInformationType").properties = {std::string("IndexToDirect")};
    lm.add("Materials").properties = {materials};
    Node& layer = g.add("Layer");
    layer.properties = {std::int32_t(0)};
    layer.add("Version").properties = {std::int32_t(100)};
    for (const char* type : {"LayerElementNormal", "LayerElementMaterial"}) {
      Node& e = layer.add("LayerElement");
      e.add("Type").properties = {std::string(type)};
      e.add("TypedIndex").properties = {std::int32_t(0)};
    }
    connect(geometry_id, model_id);

    Node& skin = object("Deformer", skin_id, "body", "Deformer", "Skin");
    skin.add("Version").properties = {std::int32_t(101)};
    skin.add("Link_DeformAcuracy").properties = {50.0};
    connect(skin_id, geometry_id);
    // Rest rotations are identity, so each joint's bind matrix is a translation; the mesh
    // sits at the origin, so Transform (mesh in the joint's bind space) is its inverse.
    for (int j = 0; j < J; ++j) {
      const std::int64_t id = next_id();
      Node& c = object("Deformer", id, s_.names[j], "SubDeformer", "Cluster");
      const Eigen::Vector3d p = body_.bind_positions[j].cast<double>() * kCm;
      c.add("Version").properties = {std::int32_t(100)};
      c.add("UserData").properties = {std::string(""), std::string("")};
      c.add("Indexes").properties = {bound[j]};
      c.add("Weights").properties = {std::vector<double>(bound[j].size(), 1.0)};
      c.add("Transform").properties = {translation_matrix(-p)};
      c.add("TransformLink").properties = {translation_matrix(p)};
      connect(id, skin_id);
      connect(joint_ids_[j], id);
    }

    Node& pose = object("Pose", next_id(), "BindPose", "Pose", "BindPose");
    pose.add("Type").properties = {std::string("BindPose")};
    pose.add("Version").properties = {std::int32_t(100)};
    pose.add("NbPoseNodes").properties = {std::int32_t(J + 1)};
    auto pose_node = [&](std::int64_t node, const Eigen::Vector3d& at) {
      Node& pn = pose.add("PoseNode");
      pn.add("Node").properties = {node};
      pn.add("Matrix").properties = {translation_matrix(at)};
    };
    pose_node(model_id, Eigen::Vector3d::Zero());
    for (int j = 0; j < J; ++j) pose_node(joint_ids_[j], body_.bind_positions[j].cast<double>() * kCm);
  }

  // The stack, its layer and every channel; returns the last key time (ticks).
  std::int64_t add_animation(std::int64_t stack_id) {
    const int J = s_.joints();
    std::vector<Channel> rotations(J);
    Channel translation;
    if (o_.sampling == Sampling::curves) {
      check_tracks_match(m_, *o_.tracks, "FBX export");
      translation = cubic_translation(o_.tracks->root_position.data());
      for (int j = 0; j < J; ++j) rotations[j] = cubic_rotation(o_.tracks->local_rotation[j].data());
    } else {
      linear_channels(translation, rotations);
    }
    std::int64_t stop = translation.times.back();
    for (const Channel& c : rotations) stop = std::max(stop, c.times.back());

    Node& stack = object("AnimationStack", stack_id, "dance", "AnimStack", "");
    Props sp(stack);
    sp.time("LocalStart", 0), sp.time("LocalStop", stop), sp.time("ReferenceStart", 0), sp.time("ReferenceStop", stop);
    const std::int64_t layer = next_id();
    object("AnimationLayer", layer, "BaseLayer", "AnimLayer", "");
    connect(layer, stack_id);
    add_channel(layer, joint_ids_[0], "T", "Lcl Translation", translation);
    for (int j = 0; j < J; ++j) add_channel(layer, joint_ids_[j], "R", "Lcl Rotation", rotations[j]);
    return stop;
  }

  // One key per frame (two for a one-frame motion, which holds its pose for a frame).
  void linear_channels(Channel& translation, std::vector<Channel>& rotations) const {
    const int T = m_.frames(), keys = std::max(T, 2), J = s_.joints();
    std::vector<Eigen::Vector3d> near(J, Eigen::Vector3d::Zero());
    for (int k = 0; k < keys; ++k) {
      const int f = std::min(k, T - 1);
      const std::int64_t t = ticks(k / double(m_.fps));
      translation.times.push_back(t);
      for (int c = 0; c < 3; ++c) translation.values[c].push_back(float(m_.root_positions[f][c] * kCm));
      for (int j = 0; j < J; ++j) {
        near[j] = quaternion_to_euler_xyz(m_.rotation(f, j).cast<double>(), near[j]);
        rotations[j].times.push_back(t);
        for (int c = 0; c < 3; ++c) rotations[j].values[c].push_back(float(near[j][c] * kDegrees));
      }
    }
  }

  // The pelvis tracks exactly: keys at the union of the components' knots, where each
  // component is one cubic per segment (split_at), with its values and one-sided slopes.
  static Channel cubic_translation(const HermiteTrack* xyz) {
    const std::vector<double> knots = shared_knots(xyz, 3);
    Channel ch;
    ch.cubic = true;
    for (double t : knots) ch.times.push_back(ticks(t));
    for (int c = 0; c < 3; ++c) {
      const HermiteTrack tr = xyz[c].split_at(knots);
      for (size_t i = 0; i < knots.size(); ++i) {
        ch.values[c].push_back(float(tr.values[i] * kCm));
        ch.out[c].push_back(i + 1 < knots.size() ? float(tr.out_slopes[i] * kCm) : 0.0f);
        ch.next_in[c].push_back(i + 1 < knots.size() ? float(tr.in_slopes[i + 1] * kCm) : 0.0f);
      }
    }
    return ch;
  }

  static Channel cubic_rotation(const HermiteTrack* xyzw) {
    const EulerKeys keys = euler_cubic_keys(xyzw);
    Channel ch;
    ch.cubic = true;
    const size_t n = keys.times.size();
    for (size_t i = 0; i < n; ++i) {
      ch.times.push_back(ticks(keys.times[i]));
      for (int c = 0; c < 3; ++c) {
        ch.values[c].push_back(float(keys.values[i][c] * kDegrees));
        ch.out[c].push_back(i + 1 < n ? float(keys.out_slopes[i][c] * kDegrees) : 0.0f);
        ch.next_in[c].push_back(i + 1 < n ? float(keys.in_slopes[i + 1][c] * kDegrees) : 0.0f);
      }
    }
    return ch;
  }

  void add_channel(std::int64_t layer, std::int64_t model, const char* node_name, const char* property,
                   const Channel& ch) {
    for (size_t i = 1; i < ch.times.size(); ++i)
      if (ch.times[i] <= ch.times[i - 1])  // importers (assimp) refuse keys out of order
        throw std::runtime_error("FBX export: two keys of one curve fall on the same FBX tick");
    const std::int64_t node_id = next_id();
    Node& cn = object("AnimationCurveNode", node_id, node_name, "AnimCurveNode", "");
    Props p(cn);
    static const char* axes[] = {"d|X", "d|Y", "d|Z"};
    for (int c = 0; c < 3; ++c) p.add(axes[c], "Number", "", "A", {double(ch.values[c][0])});
    connect(node_id, layer);
    connect(node_id, model, property);
    const size_t n = ch.times.size();
    for (int c = 0; c < 3; ++c) {
      const std::int64_t id = next_id();
      Node& curve = object("AnimationCurve", id, "", "AnimCurve", "");
      curve.add("Default").properties = {double(ch.values[c][0])};
      curve.add("KeyVer").properties = {std::int32_t(4008)};
      curve.add("KeyTime").properties = {ch.times};
      curve.add("KeyValueFloat").properties = {ch.values[c]};
      // Linear keys share one attribute; cubic keys each have their own slopes.
      std::vector<std::int32_t> flags, refs;
      std::vector<float> data;
      if (!ch.cubic) {
        flags = {kLinear}, refs = {std::int32_t(n)}, data = {0, 0, kDefaultWeights, 0};
      } else {
        for (size_t i = 0; i < n; ++i) {
          flags.push_back(kCubicBroken), refs.push_back(1);
          data.insert(data.end(), {ch.out[c][i], ch.next_in[c][i], kDefaultWeights, 0});
        }
      }
      curve.add("KeyAttrFlags").properties = {flags};
      curve.add("KeyAttrDataFloat").properties = {data};
      curve.add("KeyAttrRefCount").properties = {refs};
      connect(id, node_id, axes[c]);
    }
  }

  const Motion& m_;
  const GltfOptions& o_;
  const motion::Skeleton& s_;
  const BodyMesh body_;
  std::int64_t next_id_ = 1000000;
  std::vector<std::int64_t> joint_ids_;
  Node objects_{"Objects", {}, {}};
  std::map<std::string, int> count_;
  std::vector<std::tuple<std::string, std::int64_t, std::int64_t, std::string>> connections_;
};

}  // namespace

void write_fbx(const std::string& path, const Motion& motion, const GltfOptions& options) {
  if (core::lower_extension(path) != ".fbx")
    throw std::runtime_error("cannot write '" + path + "': an FBX file name ends in .fbx");
  check_animation_input(motion, options, "FBX export");
  const Node scene = SceneBuilder(motion, options).build();
  core::write_file_atomically(path, fbx::encode(scene));
}

}  // namespace dancenet::exporter
