#include "apps/gripper_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "apps/option_parsing.h"
#include "geometry/mesh_io.h"

namespace grasp::apps {
namespace {

namespace fs = std::filesystem;

/// Default span of a generated hand (planner::MakeHand's default argument).
constexpr double kDefaultSpan = 0.2;

const std::vector<std::string> kJawKeys = {
    "name",          "type",      "max_opening", "pad_width", "pad_height", "finger_thickness",
    "finger_length", "palm_size", "meshes",      "grip_force"};
const std::vector<std::string> kHandKeys = {"name",      "type",        "tip_radius", "link_radius",
                                            "palm_size", "palm_offset", "fingers",    "grip_force"};
const std::vector<std::string> kMeshKeys = {"part", "file", "scale", "xyz", "rpy"};
const std::vector<std::string> kFingerKeys = {"open", "closed", "base"};
const std::vector<std::string> kGeneratedKeys = {"count", "span"};

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// "'text'", "a list", "a map" or "nothing", for messages.
std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

/// A key of the file being read, for messages: "<file>: <path> (line N)".
struct Key {
  const std::string* file;
  std::string path;  ///< e.g. "meshes[0].xyz[2]"
  YAML::Mark mark;   ///< where the value (or the map holding a missing key) is

  std::string Where() const {
    std::string text = *file + ": " + path;
    if (!mark.is_null()) text += " (line " + std::to_string(mark.line + 1) + ")";
    return text;
  }
  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(Where() + ": " + problem);
  }
  Key Child(const std::string& name, const YAML::Node& node) const {
    return {file, path.empty() ? name : path + "." + name, node.Mark()};
  }
  Key Item(std::size_t index, const YAML::Node& node) const {
    return {file, path + "[" + std::to_string(index) + "]", node.Mark()};
  }
};

/// The entries of a YAML map, checked against the allowed keys (no unknown or repeated key).
class MapReader {
 public:
  MapReader(const YAML::Node& node, const Key& key, const std::vector<std::string>& allowed,
            const std::string& what)
      : key_(key) {
    if (!node.IsMap()) key.Fail("must be " + what + ", got " + Describe(node));
    for (const auto& entry : node) {
      const Key entry_key =
          key_.Child(entry.first.IsScalar() ? entry.first.Scalar() : "?", entry.first);
      if (!entry.first.IsScalar()) entry_key.Fail("a key must be a plain name");
      const std::string& name = entry.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        entry_key.Fail("unknown key (allowed: " + JoinNames(allowed) + ")");
      }
      if (!values_.emplace(name, entry.second).second) entry_key.Fail("key repeated");
    }
  }

  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  const YAML::Node& Get(const std::string& name) const { return values_.at(name); }
  Key KeyOf(const std::string& name) const { return key_.Child(name, Get(name)); }

  /// @throws InputError when the key is absent.
  void Require(const std::string& name, const std::string& hint) const {
    if (Has(name)) return;
    const std::string problem =
        "required key '" + name + "' is missing" + (hint.empty() ? "" : " (" + hint + ")");
    // at the top the map's line says nothing
    if (key_.path.empty()) throw InputError(*key_.file + ": " + problem);
    key_.Fail(problem);
  }

 private:
  Key key_;
  std::map<std::string, YAML::Node> values_;
};

/// A finite number, read exactly (std::from_chars).
double ReadNumber(const YAML::Node& node, const Key& key) {
  if (!node.IsScalar()) key.Fail("must be a number, got " + Describe(node));
  std::string text = node.Scalar();
  const char* begin = text.c_str();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (begin != end && result.ec == std::errc::result_out_of_range && result.ptr == end) {
    key.Fail("is out of the range of a double, got " + Describe(node));
  }
  if (begin == end || result.ec != std::errc() || result.ptr != end) {
    // YAML's spellings of infinity and not-a-number
    std::string lower(begin, end);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool special = lower == ".inf" || lower == "-.inf" || lower == ".nan";
    key.Fail(std::string(special ? "must be a finite number" : "must be a number") + ", got " +
             Describe(node));
  }
  if (!std::isfinite(value)) key.Fail("must be a finite number, got " + Describe(node));
  return value;
}

/// An integer written in decimal digits (an optional sign).
int ReadInt(const YAML::Node& node, const Key& key) {
  if (!node.IsScalar()) key.Fail("must be an integer, got " + Describe(node));
  const std::string& text = node.Scalar();
  int value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    key.Fail("must be an integer, got " + Describe(node));
  }
  return value;
}

/// A list of exactly 3 finite numbers.
Eigen::Vector3d ReadVector3(const YAML::Node& node, const Key& key) {
  if (!node.IsSequence() || node.size() != 3) {
    key.Fail("must be a list of 3 numbers, got " +
             (node.IsSequence() ? "a list of " + std::to_string(node.size()) : Describe(node)));
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v(i) = ReadNumber(node[i], key.Item(i, node[i]));
  return v;
}

/// A scalar read as text (a number is taken as its text).
std::string ReadString(const YAML::Node& node, const Key& key) {
  if (!node.IsScalar()) key.Fail("must be a string, got " + Describe(node));
  return node.Scalar();
}

void ReadOptional(const MapReader& map, const std::string& name, double* value) {
  if (map.Has(name)) *value = ReadNumber(map.Get(name), map.KeyOf(name));
}

void ReadOptional(const MapReader& map, const std::string& name, Eigen::Vector3d* value) {
  if (map.Has(name)) *value = ReadVector3(map.Get(name), map.KeyOf(name));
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

planner::GripperMesh ReadMesh(const YAML::Node& node, const Key& key, const std::string& base_dir) {
  const MapReader map(node, key, kMeshKeys, "a map with part and file");
  planner::GripperMesh part;

  // which part
  map.Require("part", "palm, left_finger or right_finger");
  const std::string name = ReadString(map.Get("part"), map.KeyOf("part"));
  bool known = false;
  for (planner::JawPart candidate :
       {planner::JawPart::kPalm, planner::JawPart::kLeftFinger, planner::JawPart::kRightFinger}) {
    if (name == planner::ToString(candidate)) {
      part.part = candidate;
      known = true;
    }
  }
  if (!known) {
    map.KeyOf("part").Fail("unknown part '" + name +
                           "' (expected palm, left_finger or right_finger)");
  }

  // pose and scale
  ReadOptional(map, "scale", &part.scale);
  if (!(part.scale > 0.0)) {
    map.KeyOf("scale").Fail("must be a positive number, got " + FormatNumber(part.scale));
  }
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  ReadOptional(map, "xyz", &xyz);
  ReadOptional(map, "rpy", &rpy);
  part.X_GP = Eigen::Isometry3d::Identity();
  part.X_GP.translation() = xyz;
  part.X_GP.linear() = RotationFromRpy(rpy);

  // the file, relative to the config's directory
  map.Require("file", "a mesh file");
  const Key file_key = map.KeyOf("file");
  const std::string file = ReadString(map.Get("file"), file_key);
  if (file.empty()) file_key.Fail("must name a mesh file");
  fs::path path(file);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (!error) path = absolute;
  part.source = path.lexically_normal().string();
  try {
    part.mesh = geometry::LoadMesh(part.source).mesh;
  } catch (const geometry::MeshError& e) {
    file_key.Fail(e.what());
  }
  part.mesh.vertices *= part.scale;
  return part;
}

void ReadJaw(const MapReader& map, const std::string& base_dir, planner::ParallelJawParams* jaw) {
  ReadOptional(map, "max_opening", &jaw->max_opening);
  ReadOptional(map, "pad_width", &jaw->pad_width);
  ReadOptional(map, "pad_height", &jaw->pad_height);
  ReadOptional(map, "finger_thickness", &jaw->finger_thickness);
  ReadOptional(map, "finger_length", &jaw->finger_length);
  ReadOptional(map, "palm_size", &jaw->palm_size);
  if (!map.Has("meshes")) return;
  const YAML::Node& meshes = map.Get("meshes");
  const Key key = map.KeyOf("meshes");
  if (!meshes.IsSequence()) key.Fail("must be a list of meshes, got " + Describe(meshes));
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    jaw->meshes.push_back(ReadMesh(meshes[i], key.Item(i, meshes[i]), base_dir));
  }
}

void ReadHand(const MapReader& map, planner::MultiFingerParams* hand) {
  map.Require("fingers", "a list of fingers or {count: N, span: S}");
  const YAML::Node& fingers = map.Get("fingers");
  const Key key = map.KeyOf("fingers");

  // generated fingers: the other keys default to MakeHand's values
  if (fingers.IsMap()) {
    const MapReader generated(fingers, key, kGeneratedKeys, "a map {count: N, span: S}");
    generated.Require("count", "3, 4 or 5");
    const int count = ReadInt(generated.Get("count"), generated.KeyOf("count"));
    if (count < 3 || count > 5) {
      generated.KeyOf("count").Fail("must be 3, 4 or 5, got " + std::to_string(count));
    }
    double span = kDefaultSpan;
    ReadOptional(generated, "span", &span);
    if (!(span > 0.0)) {
      generated.KeyOf("span").Fail("must be a positive number, got " + FormatNumber(span));
    }
    const std::string name = hand->name;
    *hand = planner::MakeHand(count, span).hand;
    hand->name = name;
    ReadOptional(map, "tip_radius", &hand->tip_radius);
    ReadOptional(map, "link_radius", &hand->link_radius);
    ReadOptional(map, "palm_size", &hand->palm_size);
    ReadOptional(map, "palm_offset", &hand->palm_offset);
    hand->fingers =
        planner::MakeHandFingers(count, span, -hand->palm_offset + 0.5 * hand->palm_size.z());
    return;
  }

  // listed fingers
  ReadOptional(map, "tip_radius", &hand->tip_radius);
  ReadOptional(map, "link_radius", &hand->link_radius);
  ReadOptional(map, "palm_size", &hand->palm_size);
  ReadOptional(map, "palm_offset", &hand->palm_offset);
  if (!fingers.IsSequence()) {
    key.Fail("must be a list of fingers or {count: N, span: S}, got " + Describe(fingers));
  }
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    const MapReader finger(fingers[i], key.Item(i, fingers[i]), kFingerKeys,
                           "a map {open: [x, y, z], closed: [x, y, z], base: [x, y, z]}");
    planner::FingerParams params;
    for (const std::string& name : kFingerKeys) finger.Require(name, "[x, y, z] in G, meters");
    params.p_GOpen = ReadVector3(finger.Get("open"), finger.KeyOf("open"));
    params.p_GClosed = ReadVector3(finger.Get("closed"), finger.KeyOf("closed"));
    params.p_GBase = ReadVector3(finger.Get("base"), finger.KeyOf("base"));
    hand->fingers.push_back(params);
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

planner::Gripper ParseGripperYaml(const std::string& text, const std::string& source_name,
                                  const std::string& base_dir) {
  // syntax
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::string where = source_name + ": YAML syntax error";
    if (!e.mark.is_null()) {
      where += " at line " + std::to_string(e.mark.line + 1) + ", column " +
               std::to_string(e.mark.column + 1);
    }
    throw InputError(where + ": " + e.msg);
  }
  if (root.IsNull()) throw InputError(source_name + ": is empty (expected name and type keys)");
  const Key top{&source_name, "", root.Mark()};
  if (!root.IsMap()) {
    throw InputError(source_name + ": expected a map of gripper keys, got " + Describe(root));
  }

  // the type decides the allowed keys
  planner::Gripper gripper;
  const YAML::Node& const_root = root;
  const YAML::Node type_node = const_root["type"];
  if (!type_node) {
    throw InputError(source_name +
                     ": required key 'type' is missing (parallel_jaw or multi_finger)");
  }
  const Key type_key = top.Child("type", type_node);
  const std::string type = ReadString(type_node, type_key);
  if (type == planner::ToString(planner::GripperKind::kParallelJaw)) {
    gripper.kind = planner::GripperKind::kParallelJaw;
  } else if (type == planner::ToString(planner::GripperKind::kMultiFinger)) {
    gripper.kind = planner::GripperKind::kMultiFinger;
  } else {
    type_key.Fail("unknown type '" + type + "' (expected parallel_jaw or multi_finger)");
  }
  const bool jaw = gripper.kind == planner::GripperKind::kParallelJaw;
  const MapReader map(root, top, jaw ? kJawKeys : kHandKeys, "a map of gripper keys");
  map.Require("name", "");
  const std::string name = ReadString(map.Get("name"), map.KeyOf("name"));

  // the parameters of that kind
  ReadOptional(map, "grip_force", &gripper.grip_force);
  try {
    if (jaw) {
      gripper.jaw.name = name;
      ReadJaw(map, base_dir, &gripper.jaw);
    } else {
      gripper.hand.name = name;
      ReadHand(map, &gripper.hand);
    }
    planner::ValidateGripper(gripper);
  } catch (const std::invalid_argument& e) {
    throw InputError(source_name + ": " + e.what());
  }
  return gripper;
}

planner::Gripper LoadGripper(const std::string& name_or_path) {
  // built-in names first
  const std::vector<std::string> names = planner::BuiltinGripperNames();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    return planner::MakeBuiltinGripper(name_or_path);
  }

  // else a file
  const std::string& file = name_or_path;
  std::error_code error;
  if (!fs::exists(file, error)) {
    throw InputError("gripper '" + file + "': no such file, nor a built-in gripper (" +
                     JoinNames(names) + ")");
  }
  if (fs::is_directory(file, error)) throw InputError("gripper file '" + file + "' is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("gripper file '" + file + "' cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("gripper file '" + file + "' cannot be read");
  return ParseGripperYaml(text.str(), file, fs::path(file).parent_path().string());
}

std::string GripperToYaml(const planner::Gripper& gripper) {
  std::ostringstream out;
  out << "name: " << YamlString(gripper.name()) << "\n";
  out << "type: " << planner::ToString(gripper.kind) << "\n";
  out << "grip_force: " << FormatNumber(gripper.grip_force) << "\n";
  if (gripper.kind == planner::GripperKind::kParallelJaw) {
    // jaw sizes, then the collision meshes
    const planner::ParallelJawParams& jaw = gripper.jaw;
    out << "max_opening: " << FormatNumber(jaw.max_opening) << "\n";
    out << "pad_width: " << FormatNumber(jaw.pad_width) << "\n";
    out << "pad_height: " << FormatNumber(jaw.pad_height) << "\n";
    out << "finger_thickness: " << FormatNumber(jaw.finger_thickness) << "\n";
    out << "finger_length: " << FormatNumber(jaw.finger_length) << "\n";
    out << "palm_size: " << YamlVector(jaw.palm_size) << "\n";
    if (!jaw.meshes.empty()) out << "meshes:\n";
    for (const planner::GripperMesh& part : jaw.meshes) {
      out << "  - part: " << planner::ToString(part.part) << "\n";
      out << "    file: " << YamlString(part.source) << "\n";
      out << "    scale: " << FormatNumber(part.scale) << "\n";
      out << "    xyz: " << YamlVector(part.X_GP.translation()) << "\n";
      out << "    rpy: " << YamlVector(RpyFromRotation(part.X_GP.linear())) << "\n";
    }
  } else {
    // hand sizes, then the fingers as a list
    const planner::MultiFingerParams& hand = gripper.hand;
    out << "tip_radius: " << FormatNumber(hand.tip_radius) << "\n";
    out << "link_radius: " << FormatNumber(hand.link_radius) << "\n";
    out << "palm_size: " << YamlVector(hand.palm_size) << "\n";
    out << "palm_offset: " << FormatNumber(hand.palm_offset) << "\n";
    out << "fingers:" << (hand.fingers.empty() ? " []" : "") << "\n";
    for (const planner::FingerParams& finger : hand.fingers) {
      out << "  - {open: " << YamlVector(finger.p_GOpen)
          << ", closed: " << YamlVector(finger.p_GClosed)
          << ", base: " << YamlVector(finger.p_GBase) << "}\n";
    }
  }
  return out.str();
}

}  // namespace grasp::apps
