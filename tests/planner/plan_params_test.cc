#include "planner/plan_params.h"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "test_common.h"

namespace grasp::planner {
namespace {

/// Records every field's key and use.
struct Keys {
  std::vector<std::string> options, outputs, internal, derived;
  template <typename T>
  void Visit(const FieldInfo& info, T*) {
    (info.use == FieldUse::kOption   ? options
     : info.use == FieldUse::kOutput ? outputs
                                     : internal)
        .push_back(info.key);
  }
  template <typename T>
  void Derived(const char* key, const T&) {
    derived.push_back(key);
  }
};

/// CHECKs that every option field has a help text.
struct HelpCheck {
  template <typename T>
  void Visit(const FieldInfo& info, T*) {
    if (info.use == FieldUse::kOption) {
      INFO(info.key);
      CHECK(std::string(info.help).size() > 10);
    }
  }
  template <typename T>
  void Derived(const char*, const T&) {}
};

TEST_CASE("plan params: every field has a unique key and help") {
  PlanParams params;
  Keys keys;
  params.Serialize(&keys);
  std::set<std::string> all;
  for (const auto* list : {&keys.options, &keys.outputs, &keys.internal, &keys.derived}) {
    for (const std::string& key : *list) CHECK(all.insert(key).second);
  }
  CHECK(keys.options.size() == 37);
  CHECK(keys.outputs == std::vector<std::string>{"pose_symmetry"});
  CHECK(keys.derived == std::vector<std::string>{"total_offset_wrench", "torque_origin"});
  // the option fields explain themselves
  HelpCheck help;
  params.Serialize(&help);
}

TEST_CASE("plan params: the defaults validate") { CHECK_NOTHROW(ValidatePlanParams(PlanParams{})); }

TEST_CASE("plan params: a field out of range is named with its value and range") {
  auto message = [](const std::function<void(PlanParams&)>& change) {
    PlanParams params;
    change(params);
    try {
      ValidatePlanParams(params);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  CHECK(message([](PlanParams& p) { p.samples = 0; }) ==
        "samples 0: must be between 1 and 100000000");
  CHECK(message([](PlanParams& p) { p.antipodal.approach_angles = 361; }) ==
        "approach_angles 361: must be between 1 and 360");
  CHECK(message([](PlanParams& p) { p.collision.clearance = -0.001; }) ==
        "clearance -0.001: must be a finite number >= 0");
  CHECK(message([](PlanParams& p) { p.collision.approach_step = 0.0; }) ==
        "approach_step 0: must be a finite number > 0");
  CHECK(message([](PlanParams& p) { p.antipodal.opening_margin = std::nan(""); }) ==
        "opening_margin nan: must be a number >= 0 or inf");
  CHECK(message([](PlanParams& p) { p.eval.friction.edges = 65; }) ==
        "edges 65: must be between 3 and 64");
  CHECK(message([](PlanParams& p) { p.eval.gravity.x() = INFINITY; }) ==
        "gravity: must hold finite numbers");
  CHECK(message([](PlanParams& p) { p.hand.max_depth = 0.1; }) ==
        "max_depth 0.1: must be >= min_depth 0.2");
  CHECK(message([](PlanParams& p) {
          p.collision.table = gripper::Plane{Eigen::Vector3d(0, 0, 2), 0};
        }).find("table: the normal must be a finite unit vector") == 0);
  CHECK(message([](PlanParams& p) { p.antipodal.opening_margin = INFINITY; }) == "(accepted)");
}

TEST_CASE("plan params: the gripper resolves the sampler and the pose symmetry") {
  PlanParams params;
  const PlanParams jaw = ResolvePlanParams(params, gripper::MakePandaHand());
  CHECK(jaw.sampler == SamplerKind::kAntipodal);
  CHECK(jaw.distance.symmetry == 2);
  const PlanParams hand = ResolvePlanParams(params, gripper::MakeHand(4));
  CHECK(hand.sampler == SamplerKind::kMultiFinger);
  CHECK(hand.distance.symmetry == 1);
  params.sampler = SamplerKind::kContactSet;
  CHECK(ResolvePlanParams(params, gripper::MakePandaHand()).distance.symmetry == 1);
  params.sampler = SamplerKind::kAntipodal;
  CHECK_THROWS_WITH(ResolvePlanParams(params, gripper::MakeHand(3)),
                    Catch::Contains("needs a parallel-jaw gripper"));
  params.sampler = SamplerKind::kMultiFinger;
  CHECK_THROWS_WITH(ResolvePlanParams(params, gripper::MakePandaHand()),
                    Catch::Contains("needs a multi-finger hand"));
}

TEST_CASE("plan params: enum names and their lists") {
  std::vector<std::string> names;
  for (SamplerKind kind : AllValues(SamplerKind{})) names.push_back(ToString(kind));
  CHECK(names == std::vector<std::string>{"auto", "antipodal", "multi_finger", "contact_set"});
  names.clear();
  for (ScoreKind kind : AllValues(ScoreKind{})) names.push_back(ToString(kind));
  CHECK(names == std::vector<std::string>{"min_radius", "volume", "epsilon"});
}

}  // namespace
}  // namespace grasp::planner
