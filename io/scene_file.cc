#include "io/scene_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "common/format.h"
#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "geometry/sphere_directions.h"
#include "io/document_reader.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/yaml.h"
#include "planner/grasp_collision.h"

namespace grasp::io {
namespace {

/// How far a quaternion's or a plane normal's length may be from 1.
constexpr double kUnitTolerance = 1e-6;
/// Sides of a cylinder obstacle's mesh.
constexpr int kCylinderSides = 32;
/// Geodesic dome level of a sphere obstacle's mesh (20 * 4^2 triangles).
constexpr int kSphereLevel = 2;

/// [x, y, z, qw, qx, qy, qz] as a rigid motion.
Eigen::Isometry3d PoseOf(const DocumentNode& node) {
  const std::vector<double> v = node.Numbers(7);
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (std::abs(q.norm() - 1.0) > kUnitTolerance) {
    node.Fail("the quaternion [qw, qx, qy, qz] must have length 1 (it has " +
              std::to_string(q.norm()) + ")");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

/// A length unit: m, cm or mm.
LengthUnit UnitOf(const DocumentNode& node) {
  const std::string text = node.String();
  for (const LengthUnit unit :
       {LengthUnit::kMeters, LengthUnit::kCentimeters, LengthUnit::kMillimeters}) {
    if (text == ToString(unit)) return unit;
  }
  node.Fail("must be m, cm or mm, got '" + text + "'");
  return LengthUnit::kMeters;
}

/// A positive finite length.
double LengthOf(const DocumentNode& node) {
  const double value = node.Number();
  if (!(value > 0.0)) node.Fail("must be a positive length in meters");
  return value;
}

/// `text` relative to the scene's folder, unless absolute.
std::string Resolve(const std::string& scene, const std::string& text) {
  const std::filesystem::path p(text);
  if (p.is_absolute()) return text;
  return (std::filesystem::path(scene).parent_path() / p).lexically_normal().string();
}

SceneObstacle ObstacleOf(const DocumentNode& node, const std::string& path) {
  node.CheckKeys({"mesh", "box", "cylinder", "sphere", "pose", "units"});
  SceneObstacle o;
  int kinds = 0;
  if (const auto mesh = node.Find("mesh")) {
    ++kinds;
    o.kind = SceneObstacle::Kind::kMesh;
    o.mesh = Resolve(path, mesh->String());
  }
  if (const auto box = node.Find("box")) {
    ++kinds;
    o.kind = SceneObstacle::Kind::kBox;
    const std::vector<double> size = box->Numbers(3);
    for (int i = 0; i < 3; ++i) {
      if (!(size[i] > 0.0)) box->Fail("must be 3 positive lengths in meters");
      o.size(i) = size[i];
    }
  }
  if (const auto cylinder = node.Find("cylinder")) {
    ++kinds;
    o.kind = SceneObstacle::Kind::kCylinder;
    const std::vector<double> v = cylinder->Numbers(2);
    if (!(v[0] > 0.0) || !(v[1] > 0.0)) cylinder->Fail("must be [radius, length], positive, m");
    o.radius = v[0];
    o.length = v[1];
  }
  if (const auto sphere = node.Find("sphere")) {
    ++kinds;
    o.kind = SceneObstacle::Kind::kSphere;
    o.radius = LengthOf(*sphere);
  }
  if (kinds != 1) node.Fail("must be exactly one of mesh, box, cylinder or sphere");
  if (const auto units = node.Find("units")) {
    if (o.kind != SceneObstacle::Kind::kMesh) units->Fail("applies to a mesh only");
    o.units = UnitOf(*units);
  }
  o.X_WB = PoseOf(node.Get("pose"));
  return o;
}

}  // namespace

const char* ToString(SceneObstacle::Kind kind) {
  switch (kind) {
    case SceneObstacle::Kind::kMesh:
      return "mesh";
    case SceneObstacle::Kind::kBox:
      return "box";
    case SceneObstacle::Kind::kCylinder:
      return "cylinder";
    case SceneObstacle::Kind::kSphere:
      return "sphere";
  }
  return "?";
}

SceneFile ReadSceneFile(const std::string& path) {
  const std::string where = "scene '" + path + "'";
  CheckInputFile(path, "scene");
  const YamlDocument yaml = ParseYaml(ReadInputFile(path, where), where);
  const DocumentNode top = yaml.Top(where);
  if (!top.IsObject()) throw InputError(where + ": expected a mapping (frame, object, ...)");
  top.CheckKeys({"frame", "object", "obstacles", "support"});
  SceneFile scene;
  scene.path = path;
  if (const auto frame = top.Find("frame")) scene.frame = frame->String();
  const DocumentNode object = top.Get("object");
  object.CheckKeys({"mesh", "pose", "units"});
  scene.object_mesh = Resolve(path, object.Get("mesh").String());
  scene.X_WO = PoseOf(object.Get("pose"));
  if (const auto units = object.Find("units")) scene.object_units = UnitOf(*units);
  if (const auto obstacles = top.Find("obstacles")) {
    const std::size_t n = obstacles->Size("a list of obstacles");
    if (n > static_cast<std::size_t>(kMaxSceneObstacles)) {
      obstacles->Fail("holds " + std::to_string(n) + " obstacles, more than " +
                      std::to_string(kMaxSceneObstacles));
    }
    for (std::size_t i = 0; i < n; ++i)
      scene.obstacles.push_back(ObstacleOf(obstacles->At(i), path));
  }
  if (const auto support = top.Find("support")) {
    support->CheckKeys({"plane"});
    const DocumentNode plane = support->Get("plane");
    const std::vector<double> v = plane.Numbers(4);
    const Eigen::Vector4d p(v[0], v[1], v[2], v[3]);
    if (std::abs(p.head<3>().norm() - 1.0) > kUnitTolerance) {
      plane.Fail("the normal [nx, ny, nz] must have length 1");
    }
    scene.support_W = p;
  }
  return scene;
}

std::vector<geometry::TriangleMesh> ObstaclesInO(const SceneFile& scene) {
  const Eigen::Isometry3d X_OW = scene.X_WO.inverse();
  std::vector<geometry::TriangleMesh> out;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const SceneObstacle& o = scene.obstacles[i];
    geometry::TriangleMesh mesh;
    switch (o.kind) {
      case SceneObstacle::Kind::kMesh: {
        geometry::LoadedMesh loaded;
        try {
          CheckInputFile(o.mesh, "mesh");
          loaded = geometry::LoadMesh(o.mesh);
        } catch (const std::exception& e) {
          throw InputError("scene '" + scene.path + "': obstacles[" + std::to_string(i) +
                           "]: " + e.what());
        }
        mesh = std::move(loaded.mesh);
        mesh.vertices /= UnitsPerMeter(o.units);
        break;
      }
      case SceneObstacle::Kind::kBox:
        mesh = geometry::MakeBox(o.size);
        break;
      case SceneObstacle::Kind::kCylinder:
        mesh = geometry::MakeCylinder(o.radius, o.length, kCylinderSides);
        break;
      case SceneObstacle::Kind::kSphere: {
        const geometry::DirectionSet dome = geometry::GeodesicDome(kSphereLevel);
        mesh.vertices = o.radius * dome.directions;
        mesh.triangles = dome.triangles;
        break;
      }
    }
    const Eigen::Isometry3d X_OB = X_OW * o.X_WB;
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
      mesh.vertices.row(v) = (X_OB * Eigen::Vector3d(mesh.vertices.row(v).transpose())).transpose();
    }
    out.push_back(std::move(mesh));
  }
  return out;
}

std::optional<gripper::Plane> SupportInO(const SceneFile& scene) {
  if (!scene.support_W) return std::nullopt;
  // n_W . p_W = d_W with p_W = X_WO p_O: n_O = R_WO^T n_W, d_O = d_W - n_W . p_WO
  const Eigen::Vector3d n_W = scene.support_W->head<3>();
  gripper::Plane plane_O;
  plane_O.normal = scene.X_WO.linear().transpose() * n_W;
  plane_O.offset = (*scene.support_W)(3) - n_W.dot(scene.X_WO.translation());
  return plane_O;
}

std::vector<std::string> SceneWarnings(const SceneFile& scene, const planner::PlannerModel& model) {
  std::vector<std::string> out;
  const std::string where = "scene '" + scene.path + "': ";
  const geometry::TriangleMesh& object = model.object().mesh;
  // a vertex of one inside, or on, the other
  auto meets = [](const gripper::ObjectCollider& solid, const geometry::TriangleMesh& other) {
    const Eigen::Vector3d lower = solid.mesh().vertices.colwise().minCoeff().transpose();
    const Eigen::Vector3d upper = solid.mesh().vertices.colwise().maxCoeff().transpose();
    for (Eigen::Index v = 0; v < other.vertices.rows(); ++v) {
      const Eigen::Vector3d p = other.vertices.row(v).transpose();
      if ((p.array() < lower.array()).any() || (p.array() > upper.array()).any()) continue;
      if (solid.Contains(p) || solid.DistanceToSphere(p, 0.0).distance <= 0.0) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < model.obstacles().size(); ++i) {
    const gripper::ObjectCollider& obstacle = *model.obstacles()[i];
    if (meets(obstacle, object) || meets(model.collider(), obstacle.mesh())) {
      out.push_back(where + "obstacles[" + std::to_string(i) + "] (" +
                    ToString(scene.obstacles[i].kind) +
                    ") meets the object: grasps near it are rejected");
    }
  }
  if (const std::optional<gripper::Plane> support = SupportInO(scene)) {
    double lowest = std::numeric_limits<double>::infinity();
    for (Eigen::Index v = 0; v < object.vertices.rows(); ++v) {
      lowest = std::min(lowest,
                        support->normal.dot(object.vertices.row(v).transpose()) - support->offset);
    }
    if (lowest < -1e-6) {
      out.push_back(where + "the object reaches " + FormatNumber(-lowest) + " m below its support");
    }
  }
  return out;
}

namespace {

Json Rows(const Eigen::Isometry3d& X) {
  Json m = Json::array();
  for (int i = 0; i < 4; ++i) {
    m.push_back({X.matrix()(i, 0), X.matrix()(i, 1), X.matrix()(i, 2), X.matrix()(i, 3)});
  }
  return m;
}

}  // namespace

void AddSceneToPlan(const SceneFile& scene, const planner::PlannerModel& model,
                    const planner::CollisionParams& params, const planner::PlanResult& plan,
                    Json* document) {
  (*document)["scene"] = SceneToJson(scene);
  Json& grasps = (*document)["grasps"];
  for (std::size_t i = 0; i < plan.grasps.size() && i < grasps.size(); ++i) {
    const planner::GraspCandidate& c = plan.grasps[i].candidate;
    grasps[i]["X_WG"] = Rows(scene.X_WO * c.X_OG);
    const double clearance = planner::ObstacleClearance(model, c, params);
    grasps[i]["clearance"] = std::isfinite(clearance) ? Json(clearance) : Json(nullptr);
  }
}

void ApplySceneToSetup(const SceneFile& scene, PlanSetup* setup) {
  if (scene.object_units) {
    if (setup->units != LengthUnit::kAuto && setup->units != *scene.object_units) {
      throw InputError("--units " + std::string(ToString(setup->units)) +
                       " and the scene's object units " + ToString(*scene.object_units) +
                       " differ");
    }
    setup->units = *scene.object_units;
  }
  if (scene.support_W) {
    if (setup->params.collision.table) {
      throw InputError("--table and the scene's support are both given: give one");
    }
    setup->params.collision.table = SupportInO(scene);
  }
}

namespace {

/// A number with every bit kept.
std::string Exact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

/// [x, y, z, qw, qx, qy, qz] of X (qw >= 0).
std::string PoseText(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& p = X.translation();
  return "[" + Exact(p.x()) + ", " + Exact(p.y()) + ", " + Exact(p.z()) + ", " + Exact(q.w()) +
         ", " + Exact(q.x()) + ", " + Exact(q.y()) + ", " + Exact(q.z()) + "]";
}

/// A mesh entry's {mesh: "PATH", units: U} part, the path relative to `folder`.
std::string MeshText(const std::string& mesh, std::optional<LengthUnit> units,
                     const std::string& folder) {
  std::error_code error;
  const std::filesystem::path relative = std::filesystem::relative(
      std::filesystem::absolute(mesh), std::filesystem::absolute(folder), error);
  const std::string path = error || relative.empty() ? mesh : relative.generic_string();
  std::string text = "mesh: " + Json(path).dump();
  if (units) text += std::string(", units: ") + ToString(*units);
  return text;
}

}  // namespace

std::string SceneToYaml(const SceneFile& scene, const std::string& folder,
                        const std::string& comment) {
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  out += "frame: " + Json(scene.frame).dump() + "\n";
  out += "object: {" + MeshText(scene.object_mesh, scene.object_units, folder) +
         ", pose: " + PoseText(scene.X_WO) + "}\n";
  if (!scene.obstacles.empty()) out += "obstacles:\n";
  for (const SceneObstacle& o : scene.obstacles) {
    std::string shape;
    switch (o.kind) {
      case SceneObstacle::Kind::kMesh:
        shape = MeshText(o.mesh, o.units, folder);
        break;
      case SceneObstacle::Kind::kBox:
        shape = "box: [" + Exact(o.size.x()) + ", " + Exact(o.size.y()) + ", " +
                Exact(o.size.z()) + "]";
        break;
      case SceneObstacle::Kind::kCylinder:
        shape = "cylinder: [" + Exact(o.radius) + ", " + Exact(o.length) + "]";
        break;
      case SceneObstacle::Kind::kSphere:
        shape = "sphere: " + Exact(o.radius);
        break;
    }
    out += "  - {" + shape + ", pose: " + PoseText(o.X_WB) + "}\n";
  }
  if (scene.support_W) {
    const Eigen::Vector4d& p = *scene.support_W;
    out += "support: {plane: [" + Exact(p(0)) + ", " + Exact(p(1)) + ", " + Exact(p(2)) + ", " +
           Exact(p(3)) + "]}\n";
  }
  return out;
}

Json SceneToJson(const SceneFile& scene) {
  const auto rows = Rows;
  Json out;
  out["file"] = scene.path;
  out["frame"] = scene.frame;
  out["X_WO"] = rows(scene.X_WO);
  Json obstacles = Json::array();
  for (const SceneObstacle& o : scene.obstacles) {
    Json entry;
    entry["kind"] = ToString(o.kind);
    if (o.kind == SceneObstacle::Kind::kMesh) entry["mesh"] = o.mesh;
    entry["X_WB"] = rows(o.X_WB);
    obstacles.push_back(std::move(entry));
  }
  out["obstacles"] = std::move(obstacles);
  if (scene.support_W) {
    const Eigen::Vector4d& p = *scene.support_W;
    out["support"] = {p(0), p(1), p(2), p(3)};
  } else {
    out["support"] = nullptr;
  }
  return out;
}

}  // namespace grasp::io
