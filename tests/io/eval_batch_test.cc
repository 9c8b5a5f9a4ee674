#include "io/eval_batch.h"

#include <string>
#include <vector>

#include "geometry/shapes.h"
#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

/// The paper's 2 x 2 x 5 box as a loaded object.
LoadedObject Box() {
  geometry::LoadedMesh loaded;
  loaded.mesh = geometry::MakeBox(Eigen::Vector3d(2, 2, 5));
  return MakeObject(loaded, "box");
}

/// The paper's four side contacts.
GraspInput FourContacts() {
  GraspInput grasp;
  grasp.contacts = {{{1, 0, 0}, {-1, 0, 0}},
                    {{-1, 0, 0}, {1, 0, 0}},
                    {{0, 1, 0}, {0, -1, 0}},
                    {{0, -1, 0}, {0, 1, 0}}};
  return grasp;
}

TEST_CASE("EvaluateBatch gives Evaluate's results in order for any thread count", "[io]") {
  const LoadedObject box = Box();
  const geometry::DirectionSet directions = geometry::SphericalGrid(30.0);
  EvalBatchRequest request;
  request.grasps = {FourContacts(), FourContacts()};
  request.grasps[1].contacts.resize(2);  // two opposite contacts: no force closure
  request.params.gravity = Eigen::Vector3d(0, 0, -0.1);
  request.many = true;
  for (int threads : {1, 2}) {
    request.threads = threads;
    const EvalBatchResult batch = EvaluateBatch(box, directions, request);
    REQUIRE(batch.results.size() == 2);
    CHECK(batch.warnings.empty());
    for (std::size_t g = 0; g < 2; ++g) {
      evaluator::EvalRequest one;
      one.contacts = request.grasps[g].contacts;
      one.directions = &directions;
      one.params = request.params;
      evaluator::EvalWorkspace workspace;
      const evaluator::EvalResult expected = evaluator::Evaluate(box.model, workspace, one);
      CHECK(batch.results[g].status == expected.status);
      CHECK(batch.results[g].min_radius_exact == expected.min_radius_exact);
      CHECK(batch.results[g].surface.radius == expected.surface.radius);
    }
    CHECK(batch.results[0].num_hyperplanes == 416);
    CHECK_FALSE(batch.results[1].force_closure);
  }
}

TEST_CASE("EvaluateBatch warns of misplaced contacts, or refuses them when strict", "[io]") {
  const LoadedObject box = Box();
  const geometry::DirectionSet directions = geometry::SphericalGrid(30.0);
  EvalBatchRequest request;
  request.grasps = {FourContacts(), FourContacts()};
  request.grasps[1].contacts[0].p_OC = Eigen::Vector3d(3, 0, 0);  // 2 off the surface
  request.many = true;
  request.source = "contacts file 'c.json'";
  const EvalBatchResult batch = EvaluateBatch(box, directions, request);
  REQUIRE(batch.warnings.size() == 1);
  CHECK_THAT(batch.warnings[0], Catch::StartsWith("grasp 1: contact 0 is 2 from the mesh surface"));
  request.strict = true;
  testing::CheckMessage(testing::InputErrorOf([&] { EvaluateBatch(box, directions, request); }),
                        {"contacts file 'c.json': grasp 1: contact 0 is 2", "(--strict)"});
}

TEST_CASE("EvaluateBatch names the grasp of invalid contacts and the empty task region", "[io]") {
  const LoadedObject box = Box();
  const geometry::DirectionSet directions = geometry::SphericalGrid(30.0);
  EvalBatchRequest request;
  request.grasps = {FourContacts(), FourContacts()};
  request.grasps[1].contacts[2].n_C = Eigen::Vector3d::Zero();
  request.many = true;
  request.source = "contacts";
  testing::CheckMessage(testing::InputErrorOf([&] { EvaluateBatch(box, directions, request); }),
                        {"contacts, grasps[1]: ", "contact 2"});
  request.grasps.pop_back();
  request.params.disturbance.region.kind = evaluator::TaskRegion::Kind::kSphere;
  request.params.disturbance.region.center = Eigen::Vector3d(9, 9, 9);
  request.params.disturbance.region.radius = 0.1;
  testing::CheckMessage(testing::InputErrorOf([&] { EvaluateBatch(box, directions, request); }),
                        {"--task-region 'sphere:9,9,9,0.1': "});
}

}  // namespace
}  // namespace grasp::io
