// Scene files (io/scene_file.h): what a scene reads into, the obstacles carried into O, the
// support plane in O, and one-line errors naming the field.

#include "io/scene_file.h"

#include <filesystem>
#include <string>
#include <vector>

#include "io/io_test_common.h"

namespace grasp::io {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;
using testing::ScratchDir;

/// A quarter turn about z as [qw, qx, qy, qz].
const char* kQuarterZ = "0.7071067811865476, 0, 0, 0.7071067811865476";

TEST_CASE("ReadSceneFile: the object, obstacles of every kind and the support", "[io][scene]") {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path("parts"));
  dir.Write("parts/wall.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string path = dir.Write(
      "scene.yaml", std::string("frame: table\n"
                                "object: {mesh: can.obj, pose: [0.1, 0.2, 0.3, ") +
                        kQuarterZ +
                        "], units: mm}\n"
                        "obstacles:\n"
                        "  - {box: [0.1, 0.2, 0.3], pose: [1, 0, 0, 1, 0, 0, 0]}\n"
                        "  - {cylinder: [0.05, 0.2], pose: [0, 1, 0, 1, 0, 0, 0]}\n"
                        "  - {sphere: 0.04, pose: [0, 0, 1, 1, 0, 0, 0]}\n"
                        "  - {mesh: parts/wall.obj, units: cm, pose: [0, 0, 0, 1, 0, 0, 0]}\n"
                        "support: {plane: [0, 0, 1, -0.01]}\n");
  const SceneFile scene = ReadSceneFile(path);
  CHECK(scene.frame == "table");
  CHECK(scene.object_mesh == dir.path("can.obj"));
  REQUIRE(scene.object_units);
  CHECK(*scene.object_units == LengthUnit::kMillimeters);
  CHECK((scene.X_WO.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm() < 1e-15);
  // x of O along y of W
  CHECK((scene.X_WO.linear().col(0) - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  REQUIRE(scene.obstacles.size() == 4);
  CHECK(scene.obstacles[0].kind == SceneObstacle::Kind::kBox);
  CHECK(scene.obstacles[0].size == Eigen::Vector3d(0.1, 0.2, 0.3));
  CHECK(scene.obstacles[1].kind == SceneObstacle::Kind::kCylinder);
  CHECK(scene.obstacles[1].radius == 0.05);
  CHECK(scene.obstacles[1].length == 0.2);
  CHECK(scene.obstacles[2].kind == SceneObstacle::Kind::kSphere);
  CHECK(scene.obstacles[3].mesh == dir.path("parts/wall.obj"));
  CHECK(scene.obstacles[3].units == LengthUnit::kCentimeters);
  REQUIRE(scene.support_W);
  CHECK(*scene.support_W == Eigen::Vector4d(0, 0, 1, -0.01));

  // in O: p_O = X_OW p_W; a box centred at W (1, 0, 0) is at O (-0.2, -0.9, -0.3) rotated
  const std::vector<geometry::TriangleMesh> obstacles = ObstaclesInO(scene);
  REQUIRE(obstacles.size() == 4);
  const Eigen::Vector3d centre_O = obstacles[0].vertices.colwise().mean().transpose();
  CHECK((centre_O - scene.X_WO.inverse() * Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);
  // the box's 0.1 m along x of W is along -y of O
  const Eigen::Vector3d extent_O =
      (obstacles[0].vertices.colwise().maxCoeff() - obstacles[0].vertices.colwise().minCoeff())
          .transpose();
  CHECK((extent_O - Eigen::Vector3d(0.2, 0.1, 0.3)).norm() < 1e-12);
  // the sphere's vertices at its radius from its centre
  const Eigen::Vector3d sphere_O = scene.X_WO.inverse() * Eigen::Vector3d(0, 0, 1);
  for (Eigen::Index v = 0; v < obstacles[2].vertices.rows(); ++v) {
    CHECK((obstacles[2].vertices.row(v).transpose() - sphere_O).norm() == Approx(0.04));
  }
  // the mesh in centimetres: its 1-unit edge is 1 cm
  const Eigen::Vector3d mesh_extent =
      (obstacles[3].vertices.colwise().maxCoeff() - obstacles[3].vertices.colwise().minCoeff())
          .transpose();
  CHECK(mesh_extent.maxCoeff() == Approx(0.01));

  // the support in O: W's points on the plane z_W = -0.01 satisfy n_O . p_O = d_O
  const std::optional<gripper::Plane> support = SupportInO(scene);
  REQUIRE(support);
  for (const Eigen::Vector3d& p_W : {Eigen::Vector3d(0, 0, -0.01), Eigen::Vector3d(3, -2, -0.01)}) {
    const Eigen::Vector3d p_O = scene.X_WO.inverse() * p_W;
    CHECK(support->normal.dot(p_O) == Approx(support->offset).margin(1e-12));
  }
  // and a point above it is on the normal's side
  const Eigen::Vector3d above_O = scene.X_WO.inverse() * Eigen::Vector3d(0, 0, 0.5);
  CHECK(support->normal.dot(above_O) > support->offset);
}

TEST_CASE("ReadSceneFile: bad scenes are refused in one line naming the field", "[io][scene]") {
  ScratchDir dir;
  const std::string object = "object: {mesh: can.obj, pose: [0, 0, 0, 1, 0, 0, 0]}\n";
  struct Case {
    std::string text;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"object: {mesh: can.obj, pose: [0, 0, 0, 1, 1, 0, 0]}\n", {"object.pose", "length 1"}},
      {"object: {mesh: can.obj, pose: [0, 0, 0, 1]}\n", {"object.pose"}},
      {"object: {pose: [0, 0, 0, 1, 0, 0, 0]}\n", {"object.mesh"}},
      {"obstacles: []\n", {"object"}},
      {object + "objects: 1\n", {"objects", "unknown key"}},
      {object + "obstacles:\n  - {box: [0.1, -0.2, 0.3], pose: [0, 0, 0, 1, 0, 0, 0]}\n",
       {"obstacles[0].box", "positive"}},
      {object +
           "obstacles:\n  - {box: [0.1, 0.2, 0.3], sphere: 0.1, pose: [0, 0, 0, 1, 0, 0, 0]}\n",
       {"obstacles[0]", "exactly one"}},
      {object + "obstacles:\n  - {pose: [0, 0, 0, 1, 0, 0, 0]}\n", {"obstacles[0]", "exactly one"}},
      {object + "obstacles:\n  - {sphere: 0.1}\n", {"obstacles[0].pose"}},
      {object + "obstacles:\n  - {sphere: 0.1, units: mm, pose: [0, 0, 0, 1, 0, 0, 0]}\n",
       {"obstacles[0].units", "mesh only"}},
      {object + "obstacles:\n  - {mesh: a.obj, units: km, pose: [0, 0, 0, 1, 0, 0, 0]}\n",
       {"obstacles[0].units", "km"}},
      {object + "obstacles:\n  - {cylinder: [0.1], pose: [0, 0, 0, 1, 0, 0, 0]}\n",
       {"obstacles[0].cylinder"}},
      {object + "support: {plane: [0, 0, 2, 0]}\n", {"support.plane", "length 1"}},
      {object + "support: {height: 0}\n", {"support", "height"}},
      {"[1, 2]\n", {"mapping"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    INFO(cases[i].text);
    const std::string path = dir.Write("bad" + std::to_string(i) + ".yaml", cases[i].text);
    const std::string message = InputErrorOf([&] { ReadSceneFile(path); });
    CheckMessage(message, cases[i].parts);
    CHECK_THAT(message, Catch::Contains("bad" + std::to_string(i) + ".yaml"));
  }
  CheckMessage(InputErrorOf([&] { ReadSceneFile(dir.path("missing.yaml")); }),
               {"missing.yaml", "does not exist"});
  // a mesh obstacle that does not load names the scene and the obstacle
  const std::string missing = dir.Write(
      "mesh.yaml", object + "obstacles:\n  - {mesh: nowhere.obj, pose: [0, 0, 0, 1, 0, 0, 0]}\n");
  CheckMessage(InputErrorOf([&] { ObstaclesInO(ReadSceneFile(missing)); }),
               {"mesh.yaml", "obstacles[0]", "nowhere.obj"});
}

}  // namespace
}  // namespace grasp::io
