#include "io/gripper_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/format.h"
#include "geometry/mesh_io.h"
#include "gripper/forward_kinematics.h"
#include "gripper/kinematic_gripper.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/urdf.h"
#include "io/yaml.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;

/// Default span of a generated hand (gripper::MakeHand's default argument).
constexpr double kDefaultSpan = 0.2;

const std::vector<std::string> kJawKeys = {
    "name",          "type",      "max_opening", "pad_width",  "pad_height", "finger_thickness",
    "finger_length", "palm_size", "meshes",      "grip_force", "units"};
const std::vector<std::string> kHandKeys = {"name",        "type",       "tip_radius",
                                            "link_radius", "palm_size",  "palm_offset",
                                            "fingers",     "grip_force", "units"};
const std::vector<std::string> kMeshKeys = {"part", "file", "scale", "xyz", "rpy"};
const std::vector<std::string> kFingerKeys = {"open", "closed", "base"};
const std::vector<std::string> kGeneratedKeys = {"count", "span"};
const std::vector<std::string> kUrdfJawKeys = {"name", "type", "urdf",   "grip_force",
                                               "root", "tcp",  "joints", "contact_links"};
const std::vector<std::string> kUrdfHandKeys = {
    "name", "type", "urdf", "grip_force", "root", "tcp", "joints", "contact_links", "closing"};
const std::vector<std::string> kTcpKeys = {"link", "xyz", "rpy"};
const std::vector<std::string> kJointKeys = {"name", "open", "closed"};

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// The member `key` of a map. @throws InputError "required key 'KEY' is missing (HINT)".
DocumentNode Require(const DocumentNode& map, const std::string& key, const std::string& hint) {
  if (!map.Has(key)) {
    map.Fail("required key '" + key + "' is missing" + (hint.empty() ? "" : " (" + hint + ")"));
  }
  return map.Get(key);
}

/// A map with only `allowed` keys; `what` describes it for a value that is not a map.
void CheckMap(const DocumentNode& node, const std::vector<std::string>& allowed,
              const std::string& what) {
  if (!node.IsObject()) node.Fail("must be " + what + ", got " + node.Describe());
  node.CheckKeys(allowed);
}

void ReadOptional(const DocumentNode& map, const std::string& key, double* value) {
  if (const auto node = map.Find(key)) *value = node->Number();
}

void ReadOptional(const DocumentNode& map, const std::string& key, Eigen::Vector3d* value) {
  if (const auto node = map.Find(key)) *value = node->Vector3();
}

/// A length in the YAML's unit, as meters (`m_per_unit` from its `units` key, 1 without).
void ReadLength(const DocumentNode& map, const std::string& key, double m_per_unit,
                double* value_m) {
  if (const auto node = map.Find(key)) *value_m = m_per_unit * node->Number();
}

void ReadLength(const DocumentNode& map, const std::string& key, double m_per_unit,
                Eigen::Vector3d* value_m) {
  if (const auto node = map.Find(key)) *value_m = m_per_unit * node->Vector3();
}

/// Sizes a gripper may have when its YAML gives no `units`: outside, the YAML is refused.
constexpr double kMinPlainSize = 0.001;  // m
constexpr double kMaxPlainSize = 1.0;    // m

/// Meters per unit of the YAML's `units` key (m, cm or mm); nullopt without the key.
std::optional<double> ReadUnits(const DocumentNode& top) {
  const auto node = top.Find("units");
  if (!node) return std::nullopt;
  const std::string unit = node->String();
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  node->Fail("unknown unit '" + unit + "' (expected m, cm or mm)");
}

/// Refuses a gripper size outside 1 mm .. 1 m when the YAML says nothing of its units.
void CheckPlainSize(const DocumentNode& node, const std::string& what, double size) {
  if (size >= kMinPlainSize && size <= kMaxPlainSize) return;
  const char* guess = size > kMaxPlainSize ? "millimetres? add 'units: mm'"
                                           : "kilometres? give the sizes in meters";
  node.Fail(what + " " + FormatNumber(size) + " is outside 1 mm .. 1 m (" + guess +
            ", or 'units: m' to keep these values)");
}

/// R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's fixed-axis roll-pitch-yaw).
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll); roll = 0 at gimbal lock.
Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  Eigen::Vector3d rpy(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  if (std::abs(R(2, 0)) < 1.0 - 1e-12) {
    rpy = Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
  }
  // no "-0" in the output
  return rpy.array() + 0.0;
}

gripper::GripperMesh ReadMesh(const DocumentNode& map, const std::string& base_dir,
                              double m_per_unit) {
  CheckMap(map, kMeshKeys, "a map with part and file");
  gripper::GripperMesh part;

  // which part
  const DocumentNode part_node = Require(map, "part", "palm, left_finger or right_finger");
  const std::string name = part_node.String();
  bool known = false;
  for (gripper::JawPart candidate :
       {gripper::JawPart::kPalm, gripper::JawPart::kLeftFinger, gripper::JawPart::kRightFinger}) {
    if (name == gripper::ToString(candidate)) {
      part.part = candidate;
      known = true;
    }
  }
  if (!known) {
    part_node.Fail("unknown part '" + name + "' (expected palm, left_finger or right_finger)");
  }

  // pose and scale
  ReadOptional(map, "scale", &part.scale);
  if (!(part.scale > 0.0)) {
    map.Get("scale").Fail("must be a positive number, got " + FormatNumber(part.scale));
  }
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  ReadLength(map, "xyz", m_per_unit, &xyz);
  ReadOptional(map, "rpy", &rpy);
  part.X_GP = Eigen::Isometry3d::Identity();
  part.X_GP.translation() = xyz;
  part.X_GP.linear() = RotationFromRpy(rpy);

  // the file, relative to the config's directory
  const DocumentNode file_node = Require(map, "file", "a mesh file");
  const std::string file = file_node.String();
  if (file.empty()) file_node.Fail("must name a mesh file");
  fs::path path(file);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (!error) path = absolute;
  part.source = path.lexically_normal().string();
  try {
    CheckInputFile(part.source, "mesh file");
    part.mesh = geometry::LoadMesh(part.source).mesh;
  } catch (const InputError& e) {
    file_node.Fail(e.what());
  } catch (const geometry::MeshError& e) {
    file_node.Fail(e.what());
  }
  part.mesh.vertices *= part.scale;
  return part;
}

void ReadJaw(const DocumentNode& map, const std::string& base_dir, double m_per_unit,
             gripper::ParallelJawParams* jaw) {
  ReadLength(map, "max_opening", m_per_unit, &jaw->max_opening);
  ReadLength(map, "pad_width", m_per_unit, &jaw->pad_width);
  ReadLength(map, "pad_height", m_per_unit, &jaw->pad_height);
  ReadLength(map, "finger_thickness", m_per_unit, &jaw->finger_thickness);
  ReadLength(map, "finger_length", m_per_unit, &jaw->finger_length);
  ReadLength(map, "palm_size", m_per_unit, &jaw->palm_size);
  const auto meshes = map.Find("meshes");
  if (!meshes) return;
  for (std::size_t i = 0; i < meshes->Size("a list of meshes"); ++i) {
    jaw->meshes.push_back(ReadMesh(meshes->At(i), base_dir, m_per_unit));
  }
}

/// The largest distance between two open fingertips, in m.
double OpenSpan(const gripper::MultiFingerParams& hand) {
  double span = 0.0;
  for (const gripper::FingerParams& a : hand.fingers) {
    for (const gripper::FingerParams& b : hand.fingers) {
      span = std::max(span, (a.p_GOpen - b.p_GOpen).norm());
    }
  }
  return span;
}

void ReadHand(const DocumentNode& map, double m_per_unit, gripper::MultiFingerParams* hand) {
  const DocumentNode fingers = Require(map, "fingers", "a list of fingers or {count: N, span: S}");

  // generated fingers: the other keys default to MakeHand's values
  if (fingers.IsObject()) {
    CheckMap(fingers, kGeneratedKeys, "a map {count: N, span: S}");
    const DocumentNode count_node = Require(fingers, "count", "3, 4 or 5");
    const int count = count_node.Int();
    if (count < 3 || count > 5) count_node.Fail("must be 3, 4 or 5, got " + std::to_string(count));
    double span = kDefaultSpan;
    ReadLength(fingers, "span", m_per_unit, &span);
    if (!(span > 0.0)) {
      fingers.Get("span").Fail("must be a positive number, got " + FormatNumber(span));
    }
    const std::string name = hand->name;
    *hand = gripper::MakeHand(count, span).hand;
    hand->name = name;
    ReadLength(map, "tip_radius", m_per_unit, &hand->tip_radius);
    ReadLength(map, "link_radius", m_per_unit, &hand->link_radius);
    ReadLength(map, "palm_size", m_per_unit, &hand->palm_size);
    ReadLength(map, "palm_offset", m_per_unit, &hand->palm_offset);
    hand->fingers =
        gripper::MakeHandFingers(count, span, -hand->palm_offset + 0.5 * hand->palm_size.z());
    return;
  }

  // listed fingers
  ReadLength(map, "tip_radius", m_per_unit, &hand->tip_radius);
  ReadLength(map, "link_radius", m_per_unit, &hand->link_radius);
  ReadLength(map, "palm_size", m_per_unit, &hand->palm_size);
  ReadLength(map, "palm_offset", m_per_unit, &hand->palm_offset);
  const std::size_t count = fingers.Size("a list of fingers or {count: N, span: S}");
  for (std::size_t i = 0; i < count; ++i) {
    const DocumentNode finger = fingers.At(i);
    CheckMap(finger, kFingerKeys, "a map {open: [x, y, z], closed: [x, y, z], base: [x, y, z]}");
    gripper::FingerParams params;
    for (const std::string& name : kFingerKeys) Require(finger, name, "[x, y, z] in G, meters");
    params.p_GOpen = m_per_unit * finger.Get("open").Vector3();
    params.p_GClosed = m_per_unit * finger.Get("closed").Vector3();
    params.p_GBase = m_per_unit * finger.Get("base").Vector3();
    hand->fingers.push_back(params);
  }
}

/// A file named in a gripper file: relative to the config's directory, absolute, normalised.
std::string ResolvePath(const std::string& file, const std::string& base_dir) {
  fs::path path(file);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (!error) path = absolute;
  return path.lexically_normal().string();
}

/// The names of the tree's links (or joints), for messages.
template <typename Items>
std::string NamesOf(const Items& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return JoinNames(names);
}

/// The index of the link a node names. @throws InputError naming the node and the URDF.
int LinkNamed(const DocumentNode& node, const gripper::KinematicTree& tree) {
  const std::string name = node.String();
  const int link = gripper::FindLink(tree, name);
  if (link < 0) {
    node.Fail("no link '" + name + "' in '" + tree.source + "' (its links: " + NamesOf(tree.links) +
              ")");
  }
  return link;
}

/// A URDF gripper: the tree, then the names and values resolved against it with their lines.
void ReadUrdfGripper(const DocumentNode& top, const std::string& base_dir,
                     const GripperLoadParams& load, gripper::Gripper* gripper) {
  // the URDF
  const DocumentNode urdf_node = top.Get("urdf");
  const std::string file = urdf_node.String();
  if (file.empty()) urdf_node.Fail("must name a URDF file");
  gripper::KinematicGripperParams params;
  params.urdf = ResolvePath(file, base_dir);
  gripper::KinematicTree tree;
  try {
    UrdfReadParams read;
    read.visual_meshes = load.visual_meshes;
    tree = ReadUrdf(params.urdf, read);
  } catch (const InputError& e) {
    urdf_node.Fail(e.what());
  }

  // the palm and G
  params.root_link = tree.root;
  if (const auto root = top.Find("root")) params.root_link = LinkNamed(*root, tree);
  const DocumentNode tcp = Require(top, "tcp", "{link: NAME, xyz: [x, y, z], rpy: [r, p, y]}");
  CheckMap(tcp, kTcpKeys, "a map {link: NAME, xyz: [x, y, z], rpy: [r, p, y]}");
  params.tcp_link = params.root_link;
  if (const auto link = tcp.Find("link")) params.tcp_link = LinkNamed(*link, tree);
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  ReadOptional(tcp, "xyz", &xyz);
  ReadOptional(tcp, "rpy", &rpy);
  params.X_LG.translation() = xyz;
  params.X_LG.linear() = RotationFromRpy(rpy);

  // the joints that close it, with values inside their limits
  const DocumentNode joints = Require(top, "joints", "a list of {name, open, closed}");
  if (joints.Size("a list of {name, open, closed}") == 0) joints.Fail("must list a joint");
  for (std::size_t i = 0; i < joints.Size(); ++i) {
    const DocumentNode entry = joints.At(i);
    CheckMap(entry, kJointKeys, "a map {name: JOINT, open: VALUE, closed: VALUE}");
    const DocumentNode name_node = Require(entry, "name", "a joint of the URDF");
    const std::string name = name_node.String();
    const int j = gripper::FindJoint(tree, name);
    if (j < 0) {
      name_node.Fail("no joint '" + name + "' in '" + tree.source +
                     "' (its joints: " + NamesOf(tree.joints) + ")");
    }
    const gripper::Joint& joint = tree.joints[j];
    if (joint.mimic) {
      name_node.Fail("joint '" + name + "' mimics '" + joint.mimic->joint +
                     "' in the URDF: list '" + joint.mimic->joint + "' instead");
    }
    if (joint.type == gripper::JointType::kFixed) name_node.Fail("joint '" + name + "' is fixed");
    gripper::JointRange range;
    range.joint = j;
    for (const char* key : {"open", "closed"}) {
      const DocumentNode value_node = Require(entry, key, "the joint value, rad or m");
      const double value = value_node.Number();
      if (value < joint.lower - gripper::kJointLimitTolerance ||
          value > joint.upper + gripper::kJointLimitTolerance) {
        value_node.Fail(FormatNumber(value) + " is outside the limits [" +
                        FormatNumber(joint.lower) + ", " + FormatNumber(joint.upper) +
                        "] of joint '" + name + "' (" + gripper::WhereInSource(tree, joint.line) +
                        ")");
      }
      (std::string(key) == "open" ? range.open : range.closed) = value;
    }
    for (const gripper::JointRange& other : params.joints) {
      if (other.joint == j) name_node.Fail("joint '" + name + "' is listed twice");
    }
    params.joints.push_back(range);
  }

  // the links that may touch
  const DocumentNode contacts = Require(top, "contact_links", "a list of link names");
  for (std::size_t i = 0; i < contacts.Size("a list of link names"); ++i) {
    const DocumentNode node = contacts.At(i);
    params.contact_links.push_back(LinkNamed(node, tree));
  }
  if (const auto closing = top.Find("closing")) {
    const std::string text = closing->String();
    if (text == "synergy") {
      params.closing = gripper::HandClosing::kSynergy;
    } else if (text != "independent") {
      closing->Fail("unknown closing '" + text + "' (expected independent or synergy)");
    }
  }

  // the model: what depends on the geometry is checked there
  try {
    gripper->kinematic = std::make_shared<const gripper::KinematicGripper>(
        gripper::BuildKinematicGripper(std::move(tree), std::move(params), gripper->kind));
  } catch (const std::invalid_argument& e) {
    top.Fail(e.what());
  }
  if (gripper->kind == gripper::GripperKind::kParallelJaw) {
    gripper->jaw.max_opening = gripper->kinematic->max_span;
  }
}

/// A string as a YAML scalar (plain when that reads back the same, quoted otherwise).
std::string YamlString(const std::string& text) {
  YAML::Emitter out;
  out << text;
  return out.c_str();
}

std::string YamlVector(const Eigen::Vector3d& v) {
  return "[" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + ", " + FormatNumber(v.z()) + "]";
}

}  // namespace

gripper::Gripper ParseGripperYaml(const std::string& text, const std::string& source_name,
                                  const std::string& base_dir, const GripperLoadParams& load) {
  const YamlDocument yaml = ParseYaml(text, source_name);
  const DocumentNode top = yaml.Top(source_name);
  if (top.IsNull()) throw InputError(source_name + ": is empty (expected name and type keys)");
  if (!top.IsObject()) {
    throw InputError(source_name + ": expected a map of gripper keys, got " + top.Describe());
  }

  // the type decides the allowed keys
  gripper::Gripper gripper;
  const DocumentNode type_node = Require(top, "type", "parallel_jaw or multi_finger");
  const std::string type = type_node.String();
  if (type == gripper::ToString(gripper::GripperKind::kParallelJaw)) {
    gripper.kind = gripper::GripperKind::kParallelJaw;
  } else if (type == gripper::ToString(gripper::GripperKind::kMultiFinger)) {
    gripper.kind = gripper::GripperKind::kMultiFinger;
  } else {
    type_node.Fail("unknown type '" + type + "' (expected parallel_jaw or multi_finger)");
  }
  const bool jaw = gripper.kind == gripper::GripperKind::kParallelJaw;
  const bool urdf = top.Has("urdf");
  top.CheckKeys(urdf ? (jaw ? kUrdfJawKeys : kUrdfHandKeys) : (jaw ? kJawKeys : kHandKeys));
  const std::string name = Require(top, "name", "").String();

  // a URDF gripper
  if (urdf) {
    ReadOptional(top, "grip_force", &gripper.grip_force);
    (jaw ? gripper.jaw.name : gripper.hand.name) = name;
    ReadUrdfGripper(top, base_dir, load, &gripper);
    try {
      gripper::ValidateGripper(gripper);
    } catch (const std::invalid_argument& e) {
      throw InputError(source_name + ": " + e.what());
    }
    return gripper;
  }

  // the parameters of that kind, in the YAML's units; without them, sizes of 1 mm .. 1 m
  ReadOptional(top, "grip_force", &gripper.grip_force);
  const std::optional<double> m_per_unit = ReadUnits(top);
  try {
    if (jaw) {
      gripper.jaw.name = name;
      ReadJaw(top, base_dir, m_per_unit.value_or(1.0), &gripper.jaw);
      if (!m_per_unit && top.Has("max_opening")) {
        CheckPlainSize(top.Get("max_opening"), "max_opening", gripper.jaw.max_opening);
      }
    } else {
      gripper.hand.name = name;
      ReadHand(top, m_per_unit.value_or(1.0), &gripper.hand);
      // (a wrong finger count is ValidateGripper's to report)
      const std::size_t fingers = gripper.hand.fingers.size();
      if (!m_per_unit && fingers >= 3 && fingers <= 5) {
        CheckPlainSize(top.Get("fingers"), "the open fingertips' span", OpenSpan(gripper.hand));
      }
    }
    gripper::ValidateGripper(gripper);
  } catch (const std::invalid_argument& e) {
    throw InputError(source_name + ": " + e.what());
  }
  return gripper;
}

gripper::Gripper LoadGripper(const std::string& name_or_path, const GripperLoadParams& load) {
  // built-in names first
  const std::vector<std::string> names = gripper::BuiltinGripperNames();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    return gripper::MakeBuiltinGripper(name_or_path);
  }

  // else a file
  const std::string& file = name_or_path;
  std::error_code error;
  if (!fs::exists(file, error)) {
    throw InputError("gripper '" + file + "': no such file, nor a built-in gripper (" +
                     JoinNames(names) + ")");
  }
  const std::string text = ReadInputFile(file, "gripper file");
  return ParseGripperYaml(text, file, fs::path(file).parent_path().string(), load);
}

std::string GripperToYaml(const gripper::Gripper& gripper) {
  std::ostringstream out;
  out << "name: " << YamlString(gripper.name()) << "\n";
  out << "type: " << gripper::ToString(gripper.kind) << "\n";
  out << "grip_force: " << FormatNumber(gripper.grip_force) << "\n";
  if (gripper.kinematic) {
    // a URDF gripper: the file and the names, in the tree's spelling
    const gripper::KinematicGripper& k = *gripper.kinematic;
    const gripper::KinematicTree& tree = k.tree();
    const gripper::KinematicGripperParams& p = k.params;
    out << "urdf: " << YamlString(p.urdf) << "\n";
    out << "root: " << YamlString(tree.links[p.root_link].name) << "\n";
    out << "tcp: {link: " << YamlString(tree.links[p.tcp_link].name)
        << ", xyz: " << YamlVector(p.X_LG.translation())
        << ", rpy: " << YamlVector(RpyFromRotation(p.X_LG.linear())) << "}\n";
    out << "joints:\n";
    for (const gripper::JointRange& range : p.joints) {
      out << "  - {name: " << YamlString(tree.joints[range.joint].name)
          << ", open: " << FormatNumber(range.open) << ", closed: " << FormatNumber(range.closed)
          << "}\n";
    }
    out << "contact_links: [";
    for (std::size_t i = 0; i < p.contact_links.size(); ++i) {
      out << (i ? ", " : "") << YamlString(tree.links[p.contact_links[i]].name);
    }
    out << "]\n";
    if (gripper.kind == gripper::GripperKind::kMultiFinger) {
      out << "closing: " << gripper::ToString(p.closing) << "\n";
    }
    return out.str();
  }
  // sizes outside 1 mm .. 1 m are read back only with a units key (meters: the values as they are)
  const double size = gripper.kind == gripper::GripperKind::kParallelJaw ? gripper.jaw.max_opening
                                                                         : OpenSpan(gripper.hand);
  if (!(size >= kMinPlainSize && size <= kMaxPlainSize)) out << "units: m\n";
  if (gripper.kind == gripper::GripperKind::kParallelJaw) {
    // jaw sizes, then the collision meshes
    const gripper::ParallelJawParams& jaw = gripper.jaw;
    out << "max_opening: " << FormatNumber(jaw.max_opening) << "\n";
    out << "pad_width: " << FormatNumber(jaw.pad_width) << "\n";
    out << "pad_height: " << FormatNumber(jaw.pad_height) << "\n";
    out << "finger_thickness: " << FormatNumber(jaw.finger_thickness) << "\n";
    out << "finger_length: " << FormatNumber(jaw.finger_length) << "\n";
    out << "palm_size: " << YamlVector(jaw.palm_size) << "\n";
    if (!jaw.meshes.empty()) out << "meshes:\n";
    for (const gripper::GripperMesh& part : jaw.meshes) {
      out << "  - part: " << gripper::ToString(part.part) << "\n";
      out << "    file: " << YamlString(part.source) << "\n";
      out << "    scale: " << FormatNumber(part.scale) << "\n";
      out << "    xyz: " << YamlVector(part.X_GP.translation()) << "\n";
      out << "    rpy: " << YamlVector(RpyFromRotation(part.X_GP.linear())) << "\n";
    }
  } else {
    // hand sizes, then the fingers as a list
    const gripper::MultiFingerParams& hand = gripper.hand;
    out << "tip_radius: " << FormatNumber(hand.tip_radius) << "\n";
    out << "link_radius: " << FormatNumber(hand.link_radius) << "\n";
    out << "palm_size: " << YamlVector(hand.palm_size) << "\n";
    out << "palm_offset: " << FormatNumber(hand.palm_offset) << "\n";
    out << "fingers:" << (hand.fingers.empty() ? " []" : "") << "\n";
    for (const gripper::FingerParams& finger : hand.fingers) {
      out << "  - {open: " << YamlVector(finger.p_GOpen)
          << ", closed: " << YamlVector(finger.p_GClosed)
          << ", base: " << YamlVector(finger.p_GBase) << "}\n";
    }
  }
  return out.str();
}

}  // namespace grasp::io
