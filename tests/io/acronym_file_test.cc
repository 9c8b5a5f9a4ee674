#include "io/acronym_file.h"

#include <hdf5.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "io/database_records.h"
#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

constexpr double kTol = 1e-15;

/// A dataset of doubles and its shape.
std::vector<double> ReadDoubles(hid_t file, const std::string& path, std::vector<hsize_t>* dims) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  REQUIRE(set >= 0);
  const hid_t space = H5Dget_space(set);
  dims->assign(H5Sget_simple_extent_ndims(space), 0);
  H5Sget_simple_extent_dims(space, dims->data(), nullptr);
  std::vector<double> values(H5Sget_simple_extent_npoints(space));
  REQUIRE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  H5Sclose(space);
  H5Dclose(set);
  return values;
}

/// A scalar string dataset.
std::string ReadString(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  REQUIRE(set >= 0);
  const hid_t type = H5Dget_type(set);
  REQUIRE(H5Tis_variable_str(type) > 0);
  char* text = nullptr;
  REQUIRE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text) >= 0);
  const std::string value(text);
  H5free_memory(text);
  H5Tclose(type);
  H5Dclose(set);
  return value;
}

TEST_CASE("AcronymRootFrame: ACRONYM's Panda finger markers land on the pads", "[io][acronym]") {
  CHECK(AcronymTcpOffset("panda") == kPandaTcpOffset);
  CHECK(AcronymTcpOffset("generic") == 0.0);
  const Eigen::Isometry3d X_GH = AcronymRootFrame(kPandaTcpOffset);
  // the finger markers at TCP height, x_H = +-0.041: the pad centres' side, along y_G
  CHECK((X_GH * Eigen::Vector3d(0.041, 0, 0.1034) - Eigen::Vector3d(0, 0.041, 0)).norm() < kTol);
  CHECK((X_GH * Eigen::Vector3d(-0.041, 0, 0.1034) - Eigen::Vector3d(0, -0.041, 0)).norm() < kTol);
  // the approach is shared; the frame is a rotation
  CHECK((X_GH.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() == 0.0);
  CHECK(X_GH.linear().determinant() == Approx(1.0));
}

TEST_CASE("AcronymFile: transforms, contacts, scores, object and gripper read back",
          "[io][acronym]") {
  database::StoredResult stored;
  stored.object.name = "box";
  stored.object.path = "/data/box.obj";
  stored.object.volume = 2e-5;
  stored.gripper.name = "panda";
  stored.gripper.type = "parallel_jaw";
  stored.gripper.yaml = "name: panda\n";
  stored.result.plan_json = R"({"params": {"units": "mm"}})";
  for (int k = 0; k < 2; ++k) {
    planner::PlannedGrasp grasp;
    grasp.rank = k;
    grasp.score = 0.1 - 0.01 * k;
    grasp.candidate.X_OG = Eigen::AngleAxisd(0.3 + k, Eigen::Vector3d(1, 2, 3).normalized());
    grasp.candidate.X_OG.translation() = Eigen::Vector3d(0.01, -0.02, 0.03 * k);
    grasp.candidate.width = 0.02 + 0.01 * k;
    grasp.candidate.opening = 0.04;
    grasp.candidate.draw = 7 + k;
    for (int c = 0; c < 2 + k; ++c) {
      grasp.candidate.contacts.push_back({Eigen::Vector3d(c, k, 1), {0, 0, -1}, {1, 0, 0}});
    }
    grasp.metrics.status = evaluator::EvalStatus::kOk;
    grasp.metrics.force_closure = true;
    grasp.metrics.min_radius_exact = 0.05 + k;
    grasp.metrics.volume = std::numeric_limits<double>::infinity();
    stored.result.grasps.push_back(GraspRecordOf(grasp));
  }
  testing::ScratchDir dir;
  const std::string path = dir.Write("box.h5", AcronymFile(stored));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);

  std::vector<hsize_t> dims;
  const std::vector<double> transforms = ReadDoubles(file, "grasps/transforms", &dims);
  REQUIRE(dims == std::vector<hsize_t>{2, 4, 4});
  const Eigen::Isometry3d X_GH = AcronymRootFrame(kPandaTcpOffset);
  for (int k = 0; k < 2; ++k) {
    const planner::PlannedGrasp grasp = StoredGrasps(stored)[k];
    const Eigen::Matrix4d X_OH = (grasp.candidate.X_OG * X_GH).matrix();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) CHECK(transforms[16 * k + 4 * i + j] == X_OH(i, j));
    }
  }
  CHECK(ReadDoubles(file, "grasps/widths", &dims) == std::vector<double>{0.02, 0.03});
  const std::vector<double> positions = ReadDoubles(file, "grasps/contacts/positions", &dims);
  REQUIRE(dims == std::vector<hsize_t>{2, 3, 3});
  CHECK(positions[3] == 1.0);           // grasp 0, contact 1, x
  CHECK(std::isnan(positions[2 * 3]));  // grasp 0 has 2 contacts
  CHECK(positions[9 + 2 * 3] == 2.0);   // grasp 1, contact 2, x
  const std::vector<double> min_radius =
      ReadDoubles(file, "grasps/qualities/disturbance/min_radius_exact", &dims);
  CHECK(min_radius == std::vector<double>{0.05, 1.05});
  const std::vector<double> volume =
      ReadDoubles(file, "grasps/qualities/disturbance/volume", &dims);
  CHECK(std::isinf(volume[0]));
  CHECK(H5Lexists(file, "grasps/qualities/flex", H5P_DEFAULT) == 0);
  CHECK(H5Lexists(file, "grasps/qualities/mujoco", H5P_DEFAULT) == 0);  // nothing simulated
  CHECK(ReadDoubles(file, "object/scale", &dims) == std::vector<double>{0.001});
  CHECK(ReadString(file, "object/file") == "/data/box.obj");
  CHECK(ReadString(file, "gripper/type") == "panda");
  CHECK(ReadString(file, "gripper/kind") == "parallel_jaw");
  CHECK(ReadDoubles(file, "gripper/tcp_offset", &dims) == std::vector<double>{kPandaTcpOffset});
  H5Fclose(file);
}

TEST_CASE("AcronymFile: stored validations as grasps/qualities/mujoco", "[io][acronym]") {
  database::StoredResult stored;
  stored.object.name = "box";
  stored.gripper.name = "panda";
  stored.gripper.type = "parallel_jaw";
  stored.result.plan_json = R"({"params": {"units": "m"}})";
  for (int k = 0; k < 4; ++k) {
    planner::PlannedGrasp grasp;
    grasp.rank = k;
    grasp.candidate.contacts.push_back({Eigen::Vector3d(0, 0, 1), {0, 0, -1}, {1, 0, 0}});
    stored.result.grasps.push_back(GraspRecordOf(grasp));
  }
  // 0: held, slipped at 12 N; 1: dropped, never slipped; 2: not simulated; 3: no finger touched
  database::ValidationRecord v;
  v.status = "ok";
  v.hold_success = true;
  v.breaking_force = 12.0;
  v.predicted_force = 10.0;
  v.force_ratio = 1.2;
  stored.result.grasps[0].validation = v;
  v.hold_success = false;
  v.breaking_force.reset();
  v.force_ratio.reset();
  stored.result.grasps[1].validation = v;
  v.status = "no_grasp";
  stored.result.grasps[3].validation = v;
  testing::ScratchDir dir;
  const std::string path = dir.Write("box.h5", AcronymFile(stored));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);
  std::vector<hsize_t> dims;
  const std::string mujoco = "grasps/qualities/mujoco/";
  const std::vector<double> held = ReadDoubles(file, mujoco + "object_in_gripper", &dims);
  CHECK(held == std::vector<double>{1, 0, -1, 0});
  const std::vector<double> breaking = ReadDoubles(file, mujoco + "breaking_force", &dims);
  REQUIRE(breaking.size() == 4);
  CHECK(breaking[0] == 12.0);
  CHECK(std::isinf(breaking[1]));
  CHECK(std::isnan(breaking[2]));
  CHECK(std::isnan(breaking[3]));
  const std::vector<double> predicted = ReadDoubles(file, mujoco + "predicted_force", &dims);
  CHECK(predicted[0] == 10.0);
  CHECK(std::isnan(predicted[2]));
  const std::vector<double> ratio = ReadDoubles(file, mujoco + "force_ratio", &dims);
  CHECK(ratio[0] == 1.2);
  CHECK(std::isnan(ratio[1]));
  H5Fclose(file);
}

/// The strings of a 1-D dataset.
std::vector<std::string> ReadStrings(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  REQUIRE(set >= 0);
  const hid_t type = H5Dget_type(set);
  const hid_t space = H5Dget_space(set);
  std::vector<char*> texts(H5Sget_simple_extent_npoints(space), nullptr);
  REQUIRE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) >= 0);
  std::vector<std::string> values;
  for (char* t : texts) {
    values.emplace_back(t);
    H5free_memory(t);
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(set);
  return values;
}

TEST_CASE("AcronymFile: a URDF gripper's root link, joints and TCP offset", "[io][acronym]") {
  database::StoredResult stored;
  stored.object.name = "can";
  stored.object.path = "/data/can.obj";
  stored.gripper.name = "franka_hand";
  stored.gripper.type = "parallel_jaw";
  stored.gripper.yaml = "name: franka_hand\n";
  stored.result.plan_json = R"({"params": {"units": "m"}})";
  // the root link 0.1034 behind G along z_G, turned about z_G (as panda_hand is)
  Eigen::Isometry3d X_GRoot(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  X_GRoot.translation() = Eigen::Vector3d(0, 0, -0.1034);
  std::vector<Eigen::Isometry3d> X_ORoot;
  for (int k = 0; k < 2; ++k) {
    planner::PlannedGrasp grasp;
    grasp.rank = k;
    grasp.candidate.X_OG = Eigen::AngleAxisd(0.4 + k, Eigen::Vector3d(3, 1, 2).normalized());
    grasp.candidate.X_OG.translation() = Eigen::Vector3d(0.02 * k, 0.01, -0.03);
    grasp.candidate.width = 0.05;
    grasp.candidate.contacts.push_back({Eigen::Vector3d(0, 0.025, 0), {0, -1, 0}, {1, 0, 0}});
    grasp.candidate.contacts.push_back({Eigen::Vector3d(0, -0.025, 0), {0, 1, 0}, {1, 0, 0}});
    grasp.metrics.status = evaluator::EvalStatus::kOk;
    database::GraspRecord record = GraspRecordOf(grasp);
    Json json = Json::parse(record.grasp_json);
    X_ORoot.push_back(grasp.candidate.X_OG * X_GRoot);
    Json rows = Json::array();
    for (int i = 0; i < 4; ++i) {
      rows.push_back(Json::array());
      for (int j = 0; j < 4; ++j) rows[i].push_back(X_ORoot.back().matrix()(i, j));
    }
    json["root_pose"] = rows;
    json["joints"] = {{"finger_1", 0.025 + k * 0.001}, {"finger_2", 0.025 + k * 0.001}};
    json["open_joints"] = {{"finger_1", 0.04}, {"finger_2", 0.04}};
    record.grasp_json = json.dump();
    stored.result.grasps.push_back(record);
  }
  testing::ScratchDir dir;
  const std::string path = dir.Write("can.h5", AcronymFile(stored));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);
  std::vector<hsize_t> dims;
  // the offset is the root's distance behind G: H is then ACRONYM's Panda hand frame
  const std::vector<double> offset = ReadDoubles(file, "gripper/tcp_offset", &dims);
  REQUIRE(offset.size() == 1);
  CHECK(std::abs(offset[0] - 0.1034) < 1e-12);
  const std::vector<double> transforms = ReadDoubles(file, "grasps/transforms", &dims);
  const std::vector<double> roots = ReadDoubles(file, "grasps/root_transforms", &dims);
  REQUIRE(dims == std::vector<hsize_t>{2, 4, 4});
  for (int k = 0; k < 2; ++k) {
    const Eigen::Matrix4d X_OH =
        (StoredGrasps(stored)[k].candidate.X_OG * AcronymRootFrame(kPandaTcpOffset)).matrix();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        CHECK(std::abs(transforms[16 * k + 4 * i + j] - X_OH(i, j)) < 1e-12);
        CHECK(roots[16 * k + 4 * i + j] == X_ORoot[k].matrix()(i, j));
      }
    }
  }
  CHECK(ReadStrings(file, "gripper/joint_names") ==
        std::vector<std::string>{"finger_1", "finger_2"});
  CHECK(ReadDoubles(file, "grasps/joints", &dims) ==
        std::vector<double>{0.025, 0.025, 0.025 + 0.001, 0.025 + 0.001});
  REQUIRE(dims == std::vector<hsize_t>{2, 2});
  CHECK(ReadDoubles(file, "grasps/open_joints", &dims) ==
        std::vector<double>{0.04, 0.04, 0.04, 0.04});
  H5Fclose(file);
}

}  // namespace
}  // namespace grasp::io
