#pragma once
/// @file
/// A scene file (YAML, docs/formats/scene.md): the object placed in the scene frame W, the
/// obstacles around it (meshes, boxes, cylinders, spheres) and an optional support plane; and
/// the obstacles as meshes in the object frame O, for the planner's collision checks.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/mesh.h"
#include "gripper/collision.h"
#include "io/json.h"
#include "io/object_loader.h"
#include "io/plan_config.h"
#include "planner/plan.h"
#include "planner/planner_model.h"

namespace grasp::io {

/// Most obstacles a scene may hold.
constexpr int kMaxSceneObstacles = 1000;

/// An obstacle of a scene.
struct SceneObstacle {
  enum class Kind { kMesh, kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  std::string mesh;                                        ///< kMesh: the file (resolved)
  LengthUnit units = LengthUnit::kMeters;                  ///< kMesh: the file's unit
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< kBox: edge lengths, m
  double radius = 0.0;                                     ///< kCylinder, kSphere: m
  double length = 0.0;                                     ///< kCylinder: along its z, m
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< its frame B in W
};

/// "mesh", "box", "cylinder", "sphere".
const char* ToString(SceneObstacle::Kind kind);

/// A scene as read.
struct SceneFile {
  std::string path;
  std::string frame = "W";  ///< the scene frame's name (for reports)
  std::string object_mesh;  ///< the object's mesh file (resolved against the scene's folder)
  std::optional<LengthUnit> object_units;  ///< the object mesh's unit, when given
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<SceneObstacle> obstacles;
  /// The support plane [n, d] in W: n . p = d, unit n pointing away from the solid side (as
  /// `grasp plan --table`).
  std::optional<Eigen::Vector4d> support_W;
};

/// Reads a scene file. Keys: `frame` (optional name), `object` {mesh, pose, units}, `obstacles`
/// (a list of {mesh, pose, units} or {box: [sx, sy, sz], pose}, {cylinder: [radius, length],
/// pose}, {sphere: radius, pose}), `support` {plane: [nx, ny, nz, d]}. A pose is
/// [x, y, z, qw, qx, qy, qz]: meters, and a unit quaternion (within 1e-6). Mesh paths are
/// relative to the scene file's folder.
/// @throws InputError "scene 'PATH': FIELD (line N): PROBLEM" (one line).
SceneFile ReadSceneFile(const std::string& path);

/// The obstacles as closed meshes in O (X_OW X_WB applied; cylinders with 32 sides, spheres
/// geodesic domes of 320 triangles), loaded and cleaned as meshes are.
/// @throws InputError (or geometry::MeshError) naming the scene and the obstacle for a mesh
///         that does not load.
std::vector<geometry::TriangleMesh> ObstaclesInO(const SceneFile& scene);

/// The support plane in O, when the scene has one.
std::optional<gripper::Plane> SupportInO(const SceneFile& scene);

/// What is odd about a scene planned with `model` (built with ObstaclesInO), one line each:
/// an obstacle that meets the object (a vertex of one inside or on the other), an object
/// reaching below its support (by more than 1e-6 m).
std::vector<std::string> SceneWarnings(const SceneFile& scene, const planner::PlannerModel& model);

/// Adds the scene to a plan document: the `scene` block (SceneToJson) and, per grasp, `X_WG`
/// (4 rows) and `clearance` (m, planner::ObstacleClearance; null without obstacles).
void AddSceneToPlan(const SceneFile& scene, const planner::PlannerModel& model,
                    const planner::CollisionParams& params, const planner::PlanResult& plan,
                    Json* document);

/// The scene's object units and support applied to a planning setup: the units when the scene
/// gives them, the support as the table.
/// @throws InputError for units or a table that conflict with the scene's ("--units ... and
///         the scene's object units ... differ", "--table and the scene's support are both
///         given").
void ApplySceneToSetup(const SceneFile& scene, PlanSetup* setup);

/// The scene as a scene file (YAML) that ReadSceneFile reads back: mesh paths relative to
/// `folder` (where the file goes), poses with every bit of their numbers, `comment` (one line,
/// may be empty) as its first line.
std::string SceneToYaml(const SceneFile& scene, const std::string& folder,
                        const std::string& comment);

/// The `scene` block of a plan document: file, frame, X_WO (4 rows), obstacles (each kind and
/// pose X_WB), support (plane in W, or null).
Json SceneToJson(const SceneFile& scene);

}  // namespace grasp::io
