// Tests of the planning options: the `params` block read back into options.

#include "apps/plan_options.h"

#include <string>

#include "apps/apps_test_common.h"

namespace grasp::apps {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;

/// The `params` block the options give.
Json ParamsOf(const PlanOptions& options) {
  return PlanParamsToJson(options, ResolvePlanOptions(options));
}

/// PlanParamsToJson -> PlanOptionsFromParams -> PlanParamsToJson is the identity.
void CheckRoundTrip(const PlanOptions& options) {
  const Json params = ParamsOf(options);
  const Json again = ParamsOf(PlanOptionsFromParams(params));
  INFO("params: " << params.dump());
  CHECK(again == params);
}

TEST_CASE("plan options: PlanOptionsFromParams inverts PlanParamsToJson") {
  CheckRoundTrip(PlanOptions{});

  // every option away from its default
  PlanOptions o;
  o.gripper = "generic";
  o.sampler = "antipodal";
  o.samples = 1234;
  o.top = 7;
  o.score = "epsilon";
  o.seed = 18446744073709551615ull;
  o.threads = 3;
  o.evaluator.mu = 0.55;
  o.evaluator.edges = 5;
  o.evaluator.mu_disturbance = "inf";
  o.evaluator.gravity = "0,0,-0.1";
  o.evaluator.offset_wrench = "0.01,0,0,0,0.002,1e-5";
  o.evaluator.directions = "geodesic:2";
  o.evaluator.task_region = "box:-1,-1,-1,1,1,0.5";
  o.evaluator.algorithm = "paper";
  o.evaluator.buckets = 4;
  o.table = "0,0,1,-0.05";
  o.approach_angles = 9;
  o.opening_margin = std::numeric_limits<double>::infinity();
  o.pad_rays = 7;
  o.pad_contacts = 4;
  o.pad_tolerance = 0.0015;
  o.clearance = 0.003;
  o.standoff = 0.07;
  o.approach_step = 0.005;
  o.duplicate_distance = 0.02;
  o.rotation_weight = 0.1;
  o.set_contacts = 4;
  o.config = "plan.yaml";
  CheckRoundTrip(o);

  // a hand with a finite mu_disturbance and a sphere region
  PlanOptions hand;
  hand.gripper = "hand4";
  hand.evaluator.mu_disturbance = "0.75";
  hand.evaluator.task_region = "sphere:0,0,0.1,0.05";
  hand.opening_margin = 0.0;
  CheckRoundTrip(hand);
}

TEST_CASE("plan options: PlanOptionsFromParams keeps defaults for missing keys") {
  Json params = Json::object();
  params["samples"] = 42;
  const PlanOptions o = PlanOptionsFromParams(params);
  CHECK(o.samples == 42);
  CHECK(o.top == PlanOptions{}.top);
  CHECK(o.evaluator.directions == PlanOptions{}.evaluator.directions);
}

TEST_CASE("plan options: PlanOptionsFromParams names the key of a mistyped value") {
  Json params = ParamsOf(PlanOptions{});
  params["mu"] = "lots";
  CheckMessage(InputErrorOf([&] { PlanOptionsFromParams(params, "plan 'p.json': params"); }),
               {"plan 'p.json': params.mu", "a number", "\"lots\""});
  params = ParamsOf(PlanOptions{});
  params["gravity"] = Json::array({1, 2});
  CheckMessage(InputErrorOf([&] { PlanOptionsFromParams(params); }),
               {"params.gravity", "3 numbers"});
  params = ParamsOf(PlanOptions{});
  params["samples"] = 1.5;
  CheckMessage(InputErrorOf([&] { PlanOptionsFromParams(params); }),
               {"params.samples", "an integer"});
  CheckMessage(InputErrorOf([&] { PlanOptionsFromParams(Json::array()); }),
               {"params", "an object"});
}

}  // namespace
}  // namespace grasp::apps
