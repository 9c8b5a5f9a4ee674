#pragma once
/// @file
/// Models built once per benchmark process; only the queries are timed.

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "evaluator/evaluate.h"
#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "geometry/sphere_directions.h"

namespace grasp::benchmarks {

/// A grasp ready for the surface algorithms: hull, shifted hyperplanes, disturbance set.
struct PreparedGrasp {
  evaluator::ObjectModel model;
  std::vector<evaluator::Contact> contacts;
  evaluator::EvalParams params;
  evaluator::WrenchHull hull;
  evaluator::Hyperplanes planes;
  evaluator::DisturbanceSet set;
  geometry::DirectionSet grid = geometry::SphericalGrid(10.0);
};

/// Builds the hull and hyperplanes for contacts on a model.
inline std::unique_ptr<PreparedGrasp> Prepare(evaluator::ObjectModel model,
                                              std::vector<evaluator::Contact> contacts, double mu_d,
                                              double gravity) {
  auto grasp = std::make_unique<PreparedGrasp>();
  grasp->model = std::move(model);
  grasp->contacts = std::move(contacts);
  grasp->params.disturbance.mu_d = mu_d;
  grasp->params.offset_wrench(2) = -gravity;
  evaluator::WrenchHullParams hull_params;
  hull_params.torque_scale = 1.0 / grasp->model.r_max;
  grasp->hull =
      evaluator::ComputeWrenchHull(evaluator::ComputePrimitiveWrenches(
                                       grasp->contacts, grasp->params.friction, grasp->model.p_OR),
                                   hull_params);
  grasp->planes = evaluator::ShiftHyperplanes(grasp->hull, grasp->params.offset_wrench);
  grasp->set = evaluator::BuildDisturbanceSet(grasp->model, grasp->params.disturbance);
  return grasp;
}

/// The paper's Fig. 5a grasp of the 2 x 2 x 5 box (mu 0.3, 8 edges, mu_d 1.5).
inline std::unique_ptr<PreparedGrasp> PaperBox(double gravity, double mu_d = 1.5) {
  std::vector<evaluator::Contact> contacts = {
      {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0)},
      {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)},
      {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)},
      {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)}};
  return Prepare(evaluator::BuildObjectModel(geometry::MakeBox(Eigen::Vector3d(2, 2, 5)), "box"),
                 std::move(contacts), mu_d, gravity);
}

/// Path of a YCB mesh under ../shared, or "" when absent.
inline std::string YcbMesh(const std::string& name) {
  const char* env = std::getenv("GRASP_SHARED_DIR");
  const std::filesystem::path root = env ? env : GRASP_SHARED_DIR;
  const auto path = root / "meshes/ycb" / name / "textured.obj";
  return std::filesystem::exists(path) ? path.string() : "";
}

/// A force-closure grasp of four contacts on a YCB object: two pairs of opposing surface
/// points, found by a fixed-seed search (same grasp every run).
inline std::unique_ptr<PreparedGrasp> YcbGrasp(const std::string& name, double mu_d) {
  const std::string path = YcbMesh(name);
  if (path.empty()) return nullptr;
  evaluator::ObjectModel model = evaluator::BuildObjectModel(geometry::LoadMesh(path).mesh, path);
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<int> pick(0, model.mesh.num_triangles() - 1);
  auto contact = [&](int f) {
    const auto tri = model.mesh.triangles.row(f);
    const Eigen::Vector3d p = (model.mesh.vertices.row(tri(0)) + model.mesh.vertices.row(tri(1)) +
                               model.mesh.vertices.row(tri(2)))
                                  .transpose() /
                              3.0;
    return evaluator::Contact{p, -model.face_normals.row(f).transpose()};
  };
  for (int attempt = 0; attempt < 100000; ++attempt) {
    std::vector<evaluator::Contact> contacts;
    for (int i = 0; i < 4; ++i) contacts.push_back(contact(pick(rng)));
    // opposing normals in pairs keep the search short
    if (contacts[0].n_C.dot(contacts[1].n_C) > -0.9 || contacts[2].n_C.dot(contacts[3].n_C) > -0.9)
      continue;
    evaluator::EvalRequest request;
    request.contacts = contacts;
    request.params.compute_surface = false;
    request.params.compute_volume = false;
    request.params.compute_exact = false;
    evaluator::EvalWorkspace workspace;
    if (evaluator::Evaluate(model, workspace, request).force_closure) {
      return Prepare(std::move(model), std::move(contacts), mu_d, 0.0);
    }
  }
  return nullptr;
}

}  // namespace grasp::benchmarks
