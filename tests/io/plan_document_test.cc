#include "io/plan_document.h"

#include <cmath>
#include <string>

#include "io/eval_json.h"
#include "io/io_test_common.h"
#include "io/json.h"
#include "test_common.h"

namespace grasp::io {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;

constexpr double kTol = 1e-15;

/// A grasp with every field away from its default.
planner::PlannedGrasp SomeGrasp() {
  planner::PlannedGrasp g;
  g.rank = 3;
  g.score = 0.0421;
  planner::GraspCandidate& c = g.candidate;
  c.X_OG = Eigen::Translation3d(0.1, -0.2, 0.3) *
           Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 2, 3).normalized());
  c.width = 0.05;
  c.opening = 0.07;
  c.draw = 17;
  c.p_GTips = {Eigen::Vector3d(0.01, 0, 0), Eigen::Vector3d(-0.01, 0.02, 0)};
  c.contacts = {{Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0)},
                {Eigen::Vector3d(-0.1, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)}};
  g.metrics.status = evaluator::EvalStatus::kOk;
  g.metrics.force_closure = true;
  g.metrics.offset_resistible = true;
  g.metrics.num_hyperplanes = 416;
  g.metrics.epsilon = 0.07;
  g.metrics.min_radius = 0.05;
  g.metrics.min_radius_exact = 0.0421;
  g.metrics.worst_direction = Eigen::Vector3d(0, 0, 1);
  g.metrics.worst_vertex = 5;
  g.metrics.closed = true;
  g.metrics.volume = 1e-3;
  g.metrics.volume_method = evaluator::VolumeMethod::kExact;
  g.metrics.num_directions = 614;
  g.metrics.num_vertices = 8;
  g.robust = planner::RobustScores{16, 15, 12, 0.011, 0.013, 0.02, 0.025};
  return g;
}

TEST_CASE("plan_document: a grasp reads back as it was written") {
  const planner::PlannedGrasp g = SomeGrasp();
  // through the text, as a file would carry it
  const Json json = Json::parse(DumpJson(PlannedGraspToJson(g)));
  const planner::PlannedGrasp back = PlannedGraspFromJson(DocumentNode(json, "grasp"), 0);
  CHECK(back.rank == g.rank);
  CHECK(back.score == g.score);
  CHECK_ALL_CLOSE(back.candidate.X_OG.matrix(), g.candidate.X_OG.matrix(), kTol);
  CHECK(back.candidate.width == g.candidate.width);
  CHECK(back.candidate.opening == g.candidate.opening);
  CHECK(back.candidate.draw == g.candidate.draw);
  REQUIRE(back.candidate.p_GTips.size() == 2);
  CHECK(back.candidate.p_GTips[1] == g.candidate.p_GTips[1]);
  REQUIRE(back.candidate.contacts.size() == 2);
  CHECK(back.candidate.contacts[0].t_C == g.candidate.contacts[0].t_C);
  CHECK(back.metrics.status == g.metrics.status);
  CHECK(back.metrics.num_hyperplanes == 416);
  CHECK(back.metrics.min_radius_exact == g.metrics.min_radius_exact);
  CHECK(back.metrics.worst_vertex == 5);
  CHECK(back.metrics.volume_method == evaluator::VolumeMethod::kExact);
  // the metrics block itself round-trips
  CHECK(MetricsToJson(back.metrics, 2) == MetricsToJson(g.metrics, 2));
  REQUIRE(back.robust);
  CHECK(back.robust->samples == 16);
  CHECK(back.robust->touched == 15);
  CHECK(back.robust->force_closure == 12);
  CHECK(back.robust->min_radius == 0.011);
  CHECK(back.robust->epsilon == 0.013);
  CHECK(back.robust->min_radius_mean == 0.02);
  CHECK(back.robust->epsilon_mean == 0.025);
  // without robust scores: null, and none read back
  planner::PlannedGrasp plain = g;
  plain.robust.reset();
  const Json plain_json = PlannedGraspToJson(plain);
  CHECK(plain_json.at("robust").is_null());
  CHECK_FALSE(PlannedGraspFromJson(DocumentNode(plain_json, "grasp"), 0).robust);
}

TEST_CASE("plan_document: the quaternion has w >= 0 and matches the matrix") {
  const planner::PlannedGrasp g = SomeGrasp();
  const Eigen::Vector4d q = QuaternionWxyz(g.candidate.X_OG);
  CHECK(q(0) >= 0.0);
  CHECK(std::abs(q.norm() - 1.0) < 1e-15);
  const Eigen::Quaterniond rotation(q(0), q(1), q(2), q(3));
  CHECK_ALL_CLOSE(rotation.toRotationMatrix(), g.candidate.X_OG.linear(), 1e-14);
}

TEST_CASE("plan_document: a grasp without its pose or contacts is refused, naming the field") {
  Json json = PlannedGraspToJson(SomeGrasp());
  json.erase("contacts");
  CheckMessage(InputErrorOf([&] { PlannedGraspFromJson(DocumentNode(json, "plan 'p'"), 0); }),
               {"plan 'p': contacts: is missing"});
  json = PlannedGraspToJson(SomeGrasp());
  json["pose"]["matrix"][2] = Json::array({1, 2});
  CheckMessage(InputErrorOf([&] { PlannedGraspFromJson(DocumentNode(json, "plan 'p'"), 0); }),
               {"pose.matrix[2]", "4 numbers"});
}

}  // namespace
}  // namespace grasp::io
