#include "io/urdf.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "geometry/mesh_io.h"
#include "io/input_file.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;

/// Collapses text onto one line (newlines and tabs to spaces, outer blanks trimmed).
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

/// Collects console_bridge's messages instead of printing them.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(OneLine(text));
  }
  std::vector<std::string> errors;
};

/// Routes console_bridge (urdfdom's logger) to a CapturingHandler while it lives, restoring
/// the previous handler and level after. console_bridge's handler is process-global, so
/// readers take turns.
class QuietConsole {
 public:
  QuietConsole() : lock_(Mutex()) {
    previous_handler_ = console_bridge::getOutputHandler();
    previous_level_ = console_bridge::getLogLevel();
    console_bridge::useOutputHandler(&handler_);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~QuietConsole() {
    console_bridge::setLogLevel(previous_level_);
    console_bridge::useOutputHandler(previous_handler_);
  }
  QuietConsole(const QuietConsole&) = delete;
  QuietConsole& operator=(const QuietConsole&) = delete;

  const std::vector<std::string>& errors() const { return handler_.errors; }

 private:
  static std::mutex& Mutex() {
    static std::mutex mutex;
    return mutex;
  }
  std::lock_guard<std::mutex> lock_;
  CapturingHandler handler_;
  console_bridge::OutputHandler* previous_handler_ = nullptr;
  console_bridge::LogLevel previous_level_ = console_bridge::CONSOLE_BRIDGE_LOG_WARN;
};

/// The names and lines of the <link> and <joint> elements, in file order.
struct ElementLines {
  std::vector<std::pair<std::string, int>> links;
  std::vector<std::pair<std::string, int>> joints;
};

/// Parses the XML (tinyxml, as urdfdom does) for its syntax errors with their position and
/// the lines of the elements.
/// @throws InputError "PATH:ROW:COLUMN: XML error: ..." when it does not parse.
ElementLines ScanXml(const std::string& path, const std::string& text) {
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (document.Error()) {
    std::string where = path;
    if (document.ErrorRow() > 0) {
      where +=
          ":" + std::to_string(document.ErrorRow()) + ":" + std::to_string(document.ErrorCol());
    }
    throw InputError(where + ": XML error: " + OneLine(document.ErrorDesc()));
  }
  ElementLines lines;
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return lines;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    if (const char* name = e->Attribute("name")) lines.links.emplace_back(name, e->Row());
  }
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    if (const char* name = e->Attribute("name")) lines.joints.emplace_back(name, e->Row());
  }
  return lines;
}

/// The 1-based line of `text[at]`.
int LineAt(const std::string& text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

/// Checks that the elements of `text` nest at most kMaxUrdfDepth deep, before any XML parser
/// sees it (tinyxml and urdfdom recurse once per level, and 50,000 levels overflow the stack).
/// A lexical scan: comments, CDATA, declarations and processing instructions are skipped, quoted
/// attribute values may hold '>'. Malformed XML is left to the parser.
/// @throws InputError "PATH:LINE: XML elements nest deeper than N levels".
void CheckXmlDepth(const std::string& path, const std::string& text) {
  int depth = 0;
  std::size_t at = 0;
  auto skip_past = [&](const char* end) {
    const std::size_t found = text.find(end, at);
    at = found == std::string::npos ? text.size() : found + std::char_traits<char>::length(end);
  };
  while ((at = text.find('<', at)) != std::string::npos) {
    const std::size_t start = at;
    if (text.compare(at, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (text.compare(at, 9, "<![CDATA[") == 0) {
      skip_past("]]>");
    } else if (text.compare(at, 2, "<?") == 0) {
      skip_past("?>");
    } else if (text.compare(at, 2, "<!") == 0) {
      skip_past(">");
    } else if (text.compare(at, 2, "</") == 0) {
      --depth;
      skip_past(">");
    } else {
      // a start tag: to its '>' outside quotes; "/>" closes it at once
      char quote = 0;
      ++at;
      while (at < text.size() && (quote != 0 || text[at] != '>')) {
        if (quote != 0 && text[at] == quote) {
          quote = 0;
        } else if (quote == 0 && (text[at] == '"' || text[at] == '\'')) {
          quote = text[at];
        }
        ++at;
      }
      const bool empty = at < text.size() && text[at - 1] == '/';
      ++at;
      if (!empty && ++depth > kMaxUrdfDepth) {
        throw InputError(path + ":" + std::to_string(LineAt(text, start)) +
                         ": XML elements nest deeper than " + std::to_string(kMaxUrdfDepth) +
                         " levels");
      }
    }
  }
}

/// urdfdom's model of `text`, with its messages captured.
/// @throws InputError "PATH: invalid URDF: MESSAGES" when urdfdom fails or logs an error
///         (it drops a malformed <collision> with an error but still returns a model).
urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& path, const std::string& text) {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  {
    QuietConsole quiet;
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      model.reset();
      errors.push_back(OneLine(e.what()));
    }
    errors.insert(errors.begin(), quiet.errors().begin(), quiet.errors().end());
  }
  if (model != nullptr && errors.empty()) return model;
  std::string reasons;
  for (const std::string& error : errors) {
    if (!error.empty()) reasons += (reasons.empty() ? "" : "; ") + error;
  }
  if (reasons.empty()) reasons = "urdfdom rejected it without a reason";
  if (reasons.find("No root link") != std::string::npos) {
    reasons += " (every link is a joint's child: the joints form a loop in the kinematic tree)";
  }
  throw InputError(path + ": invalid URDF: " + reasons);
}

/// The rigid motion of a urdfdom pose.
Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const urdf::Rotation& r = pose.rotation;
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

/// Reads the URDF's meshes, each file and scale once.
class MeshCache {
 public:
  using Key = std::tuple<std::string, double, double, double>;

  /// The mesh of `file` times `scale`, in meters.
  /// @throws geometry::MeshError as LoadMesh does.
  std::shared_ptr<const geometry::TriangleMesh> Get(const std::string& file,
                                                    const Eigen::Vector3d& scale) {
    const Key key{file, scale.x(), scale.y(), scale.z()};
    const auto found = meshes_.find(key);
    if (found != meshes_.end()) return found->second;

    // meters: the file's coordinates with its COLLADA unit (assimp), up axis not applied
    geometry::MeshLoadParams params;
    params.apply_collada_up_axis = false;
    auto mesh = std::make_shared<geometry::TriangleMesh>(geometry::LoadMesh(file, params).mesh);
    mesh->vertices.array().rowwise() *= scale.transpose().array();
    // a mirroring scale turns the triangles inside out: flip them back
    if (scale.prod() < 0.0) mesh->triangles.col(1).swap(mesh->triangles.col(2));
    meshes_.emplace(key, mesh);
    return mesh;
  }

 private:
  std::map<Key, std::shared_ptr<const geometry::TriangleMesh>> meshes_;
};

/// Reads one URDF file into a KinematicTree.
class UrdfReader {
 public:
  UrdfReader(std::string path, const UrdfReadParams& params)
      : path_(std::move(path)), params_(params) {
    std::error_code error;
    const fs::path absolute = fs::absolute(path_, error);
    directory_ = (error ? fs::path(path_) : absolute).parent_path().string();
  }

  gripper::KinematicTree Read() {
    const std::string text = ReadText();
    CheckXmlDepth(path_, text);
    const ElementLines lines = ScanXml(path_, text);
    const urdf::ModelInterfaceSharedPtr model = ParseWithUrdfdom(path_, text);

    gripper::KinematicTree tree;
    tree.name = model->getName();
    tree.source = path_;

    // links and joints in file order (urdfdom keeps them in maps by name)
    for (const auto& [name, line] : lines.links) {
      const urdf::LinkConstSharedPtr link = model->getLink(name);
      if (link != nullptr) tree.links.push_back(ConvertLink(*link, line));
    }
    for (const auto& [name, line] : lines.joints) {
      const urdf::JointConstSharedPtr joint = model->getJoint(name);
      if (joint != nullptr) tree.joints.push_back(ConvertJoint(*joint, line));
    }

    try {
      return gripper::BuildKinematicTree(std::move(tree));
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }

 private:
  /// "PATH:LINE: WHAT 'NAME': "
  std::string Where(int line, const std::string& what, const std::string& name) const {
    return path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what + " '" +
           name + "': ";
  }

  std::string ReadText() const { return ReadInputFile(path_, "URDF file", kMaxUrdfBytes); }

  gripper::Link ConvertLink(const urdf::Link& urdf_link, int line) {
    gripper::Link link;
    link.name = urdf_link.name;
    link.line = line;
    // urdfdom keeps every element in the arrays (the single pointers are their first)
    std::vector<urdf::CollisionSharedPtr> collisions = urdf_link.collision_array;
    if (collisions.empty() && urdf_link.collision) collisions.push_back(urdf_link.collision);
    for (const urdf::CollisionSharedPtr& collision : collisions) {
      if (collision == nullptr || collision->geometry == nullptr) continue;
      link.collisions.push_back(
          ConvertGeometry(*collision->geometry, collision->origin, link, "collision", true));
    }
    std::vector<urdf::VisualSharedPtr> visuals = urdf_link.visual_array;
    if (visuals.empty() && urdf_link.visual) visuals.push_back(urdf_link.visual);
    for (const urdf::VisualSharedPtr& visual : visuals) {
      if (visual == nullptr || visual->geometry == nullptr) continue;
      link.visuals.push_back(ConvertGeometry(*visual->geometry, visual->origin, link, "visual",
                                             params_.visual_meshes));
    }
    return link;
  }

  gripper::LinkGeometry ConvertGeometry(const urdf::Geometry& urdf_geometry,
                                        const urdf::Pose& origin, const gripper::Link& link,
                                        const std::string& role, bool load) {
    gripper::LinkGeometry geometry;
    geometry.X_LS = ToIsometry(origin);
    switch (urdf_geometry.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(urdf_geometry);
        geometry.kind = gripper::GeometryKind::kBox;
        geometry.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(urdf_geometry);
        geometry.kind = gripper::GeometryKind::kSphere;
        geometry.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(urdf_geometry);
        geometry.kind = gripper::GeometryKind::kCylinder;
        geometry.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(urdf_geometry);
        geometry.kind = gripper::GeometryKind::kMesh;
        geometry.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        LoadMeshGeometry(mesh.filename, link, role, load, &geometry);
        break;
      }
    }
    return geometry;
  }

  /// Resolves, checks and (when `load`) reads the mesh of a geometry.
  void LoadMeshGeometry(const std::string& uri, const gripper::Link& link, const std::string& role,
                        bool load, gripper::LinkGeometry* geometry) {
    const std::string where = Where(link.line, "link", link.name) + role + " mesh '" + uri + "'";
    if (!geometry->scale.allFinite() || (geometry->scale.array() == 0.0).any()) {
      std::ostringstream scale;
      scale << geometry->scale.transpose();
      throw InputError(where + ": scale must be 3 finite non-zero numbers, got " + scale.str());
    }
    const std::vector<std::string> candidates = UrdfResourceCandidates(uri, directory_);
    if (candidates.empty()) {
      throw InputError(where + ": unsupported reference (package://, file:// or a path expected)");
    }
    // the first that exists; a directory or a device there is an error, not "not found"
    const auto found = std::find_if(candidates.begin(), candidates.end(), [](const std::string& p) {
      std::error_code error;
      return fs::exists(p, error);
    });
    if (found == candidates.end()) {
      std::string tried;
      for (const std::string& candidate : candidates) {
        tried += (tried.empty() ? "" : ", ") + candidate;
      }
      throw InputError(where + ": file not found (looked for " + tried + ")");
    }
    try {
      CheckInputFile(*found, "mesh file");
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    geometry->source = *found;
    if (!load) return;
    try {
      geometry->mesh = meshes_.Get(*found, geometry->scale);
    } catch (const geometry::MeshError& e) {
      throw InputError(where + ": " + OneLine(e.what()));
    }
  }

  gripper::Joint ConvertJoint(const urdf::Joint& urdf_joint, int line) const {
    gripper::Joint joint;
    joint.name = urdf_joint.name;
    joint.line = line;
    joint.parent_link = urdf_joint.parent_link_name;
    joint.child_link = urdf_joint.child_link_name;
    joint.X_PJ = ToIsometry(urdf_joint.parent_to_joint_origin_transform);
    joint.axis_J = Eigen::Vector3d(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
    switch (urdf_joint.type) {
      case urdf::Joint::REVOLUTE:
        joint.type = gripper::JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        joint.type = gripper::JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        joint.type = gripper::JointType::kPrismatic;
        break;
      case urdf::Joint::FIXED:
        joint.type = gripper::JointType::kFixed;
        break;
      case urdf::Joint::PLANAR:
      case urdf::Joint::FLOATING:
      case urdf::Joint::UNKNOWN:
        throw InputError(Where(line, "joint", joint.name) +
                         "type is not supported (revolute, continuous, prismatic or fixed)");
    }
    if (urdf_joint.limits) {
      joint.lower = urdf_joint.limits->lower;
      joint.upper = urdf_joint.limits->upper;
    }
    if (urdf_joint.mimic) {
      gripper::JointMimic mimic;
      mimic.joint = urdf_joint.mimic->joint_name;
      mimic.multiplier = urdf_joint.mimic->multiplier;
      mimic.offset = urdf_joint.mimic->offset;
      joint.mimic = mimic;
    }
    return joint;
  }

  std::string path_;
  UrdfReadParams params_;
  std::string directory_;  ///< the URDF's folder, absolute
  MeshCache meshes_;
};

}  // namespace

std::vector<std::string> UrdfResourceCandidates(const std::string& uri,
                                                const std::string& urdf_dir) {
  const std::string package_scheme = "package://";
  const std::string file_scheme = "file://";
  const fs::path dir(urdf_dir);
  std::vector<std::string> candidates;
  auto add = [&](const fs::path& path) {
    const std::string normal = path.lexically_normal().string();
    if (std::find(candidates.begin(), candidates.end(), normal) == candidates.end()) {
      candidates.push_back(normal);
    }
  };

  if (uri.compare(0, package_scheme.size(), package_scheme) == 0) {
    // package://NAME/PATH
    const std::string rest = uri.substr(package_scheme.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 >= rest.size()) return {};
    const std::string package = rest.substr(0, slash);
    const fs::path relative = rest.substr(slash + 1);
    for (fs::path ancestor = dir; !ancestor.empty(); ancestor = ancestor.parent_path()) {
      if (ancestor.filename() == package) {
        add(ancestor / relative);
        break;
      }
      if (ancestor == ancestor.parent_path()) break;
    }
    add(dir / package / relative);
    add(dir / relative);
    return candidates;
  }
  std::string path = uri;
  if (uri.compare(0, file_scheme.size(), file_scheme) == 0) {
    path = uri.substr(file_scheme.size());
  } else if (uri.find("://") != std::string::npos) {
    return {};
  }
  if (path.empty()) return {};
  const fs::path p(path);
  add(p.is_absolute() ? p : dir / p);
  return candidates;
}

gripper::KinematicTree ReadUrdf(const std::string& path, const UrdfReadParams& params) {
  return UrdfReader(path, params).Read();
}

}  // namespace grasp::io
