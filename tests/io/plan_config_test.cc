// Tests of the planning setup: options as text, the planning config (YAML) and the `params`
// block written and read back.

#include "io/plan_config.h"

#include <limits>
#include <string>
#include <vector>

#include "io/io_test_common.h"
#include "io/params_io.h"

namespace grasp::io {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;
using testing::ScratchDir;

/// The `params` block of a setup.
Json ParamsOf(const PlanSetup& setup) { return PlanParamsToJson(setup, ResolvePlanSetup(setup)); }

/// PlanParamsToJson -> PlanSetupFromJson -> PlanParamsToJson is the identity.
void CheckRoundTrip(const PlanSetup& setup) {
  const Json params = ParamsOf(setup);
  const Json again = ParamsOf(PlanSetupFromJson(params, "params"));
  INFO("params: " << params.dump());
  CHECK(again == params);
}

/// A setup with options given as on the command line.
PlanSetup SetupOf(const std::vector<std::pair<std::string, std::string>>& options) {
  PlanSetup setup;
  for (const auto& [key, text] : options) {
    REQUIRE(ApplyParamText(&setup, key, text, "--" + key));
  }
  return setup;
}

TEST_CASE("plan config: the params block lists every documented key in order") {
  std::vector<std::string> keys;
  const Json params = ParamsOf(PlanSetup{});
  for (const auto& item : params.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"gripper",
                                         "units",
                                         "sampler",
                                         "samples",
                                         "top",
                                         "score",
                                         "seed",
                                         "threads",
                                         "mu",
                                         "edges",
                                         "mu_disturbance",
                                         "gravity",
                                         "offset_wrench",
                                         "total_offset_wrench",
                                         "torque_origin",
                                         "directions",
                                         "task_region",
                                         "algorithm",
                                         "buckets",
                                         "mass",
                                         "table",
                                         "approach_angles",
                                         "opening_margin",
                                         "pad_rays",
                                         "pad_contacts",
                                         "pad_tolerance",
                                         "contact_model",
                                         "pad_modulus",
                                         "pad_thickness",
                                         "max_squeeze_tilt",
                                         "clearance",
                                         "standoff",
                                         "approach_step",
                                         "duplicate_distance",
                                         "rotation_weight",
                                         "pose_symmetry",
                                         "set_contacts",
                                         "robust_samples",
                                         "robust_sigma_translation",
                                         "robust_sigma_rotation",
                                         "robust_sigma_mu",
                                         "robust_quantile",
                                         "config"});
}

TEST_CASE("plan config: PlanSetupFromJson inverts PlanParamsToJson") {
  CheckRoundTrip(PlanSetup{});

  // every option away from its default
  PlanSetup setup = SetupOf({{"gripper", "generic"},
                             {"sampler", "antipodal"},
                             {"samples", "1234"},
                             {"top", "7"},
                             {"score", "epsilon"},
                             {"seed", "18446744073709551615"},
                             {"threads", "3"},
                             {"mu", "0.55"},
                             {"edges", "5"},
                             {"mu_disturbance", "inf"},
                             {"gravity", "0,0,-0.1"},
                             {"offset_wrench", "0.01,0,0,0,0.002,1e-5"},
                             {"directions", "geodesic:2"},
                             {"task_region", "box:-1,-1,-1,1,1,0.5"},
                             {"algorithm", "paper"},
                             {"buckets", "4"},
                             {"table", "0,0,1,-0.05"},
                             {"approach_angles", "9"},
                             {"opening_margin", "inf"},
                             {"pad_rays", "7"},
                             {"pad_contacts", "4"},
                             {"pad_tolerance", "0.0015"},
                             {"clearance", "0.003"},
                             {"standoff", "0.07"},
                             {"approach_step", "0.005"},
                             {"duplicate_distance", "0.02"},
                             {"rotation_weight", "0.1"},
                             {"set_contacts", "4"}});
  setup.config = "plan.yaml";
  CheckRoundTrip(setup);

  // a hand with a finite mu_disturbance and a sphere region
  CheckRoundTrip(SetupOf({{"gripper", "hand4"},
                          {"mu_disturbance", "0.75"},
                          {"task_region", "sphere:0,0,0.1,0.05"},
                          {"opening_margin", "0"}}));
}

TEST_CASE("plan config: the gripper decides the sampler and the pose symmetry") {
  const Json jaw = ParamsOf(PlanSetup{});
  CHECK(jaw["sampler"] == "antipodal");
  CHECK(jaw["pose_symmetry"] == 2);
  const Json hand = ParamsOf(SetupOf({{"gripper", "hand3"}}));
  CHECK(hand["sampler"] == "multi_finger");
  CHECK(hand["pose_symmetry"] == 1);
  const Json set = ParamsOf(SetupOf({{"sampler", "contact_set"}}));
  CHECK(set["pose_symmetry"] == 1);
  CHECK(std::string(InputErrorOf([] {
          try {
            ResolvePlanSetup(SetupOf({{"gripper", "hand3"}, {"sampler", "antipodal"}}));
          } catch (const std::invalid_argument& e) {
            throw InputError(e.what());
          }
        })).find("needs a parallel-jaw gripper") != std::string::npos);
}

TEST_CASE("plan config: PlanSetupFromJson keeps defaults for missing keys") {
  Json params = Json::object();
  params["samples"] = 42;
  const PlanSetup setup = PlanSetupFromJson(params, "params");
  CHECK(setup.params.samples == 42);
  CHECK(setup.params.top == PlanSetup{}.params.top);
  CHECK(setup.gripper == "panda");
}

TEST_CASE("plan config: PlanSetupFromJson names the key of a mistyped value") {
  Json params = ParamsOf(PlanSetup{});
  params["mu"] = "lots";
  CheckMessage(InputErrorOf([&] { PlanSetupFromJson(params, "plan 'p.json': params"); }),
               {"plan 'p.json': params: mu", "'lots'", "a finite number"});
  params = ParamsOf(PlanSetup{});
  params["gravity"] = Json::array({1, 2});
  CheckMessage(InputErrorOf([&] { PlanSetupFromJson(params, "params"); }),
               {"params: gravity", "3 numbers"});
  params = ParamsOf(PlanSetup{});
  params["samples"] = 1.5;
  CheckMessage(InputErrorOf([&] { PlanSetupFromJson(params, "params"); }),
               {"params: samples", "an integer"});
  params = ParamsOf(PlanSetup{});
  params["samples"] = 0;
  CheckMessage(InputErrorOf([&] { PlanSetupFromJson(params, "params"); }),
               {"params: samples", "must be between 1 and 100000000", "got 0"});
  CheckMessage(InputErrorOf([&] { PlanSetupFromJson(Json::array(), "params"); }),
               {"params", "an object"});
}

TEST_CASE("plan config: a YAML config sets the option fields") {
  ScratchDir dir;
  const std::string path = dir.Write("c.yaml",
                                     "gripper: hand4\nsamples: 2000\nmu_disturbance: inf\n"
                                     "gravity: [0, 0, -0.1]\noffset_wrench: \"0,0,0,0,0,0.5\"\n"
                                     "table: [0, 0, 1, -0.1]\ndirections: geodesic:1\n");
  PlanSetup setup;
  ReadPlanConfig(path, &setup);
  CHECK(setup.gripper == "hand4");
  CHECK(setup.config == path);
  CHECK(setup.params.samples == 2000);
  CHECK(setup.params.eval.disturbance.mu_d == std::numeric_limits<double>::infinity());
  CHECK(setup.params.eval.gravity.z() == -0.1);
  CHECK(setup.params.eval.offset_wrench(5) == 0.5);
  REQUIRE(setup.params.collision.table);
  CHECK(setup.params.collision.table->offset == -0.1);
  CHECK(setup.params.eval.directions.kind == geometry::DirectionSpec::Kind::kGeodesic);
  // an option given afterwards (on the command line) wins
  REQUIRE(ApplyParamText(&setup, "samples", "10", "--samples"));
  CHECK(setup.params.samples == 10);
}

TEST_CASE("plan config: bad configs name the file, key and line") {
  ScratchDir dir;
  auto error = [&](const std::string& text) {
    const std::string path = dir.Write("bad.yaml", text);
    return InputErrorOf([&] {
      PlanSetup setup;
      ReadPlanConfig(path, &setup);
    });
  };
  CheckMessage(error("samples: 10\nsampels: 20\n"),
               {"config '", "sampels (line 2)", "unknown key", "allowed: gripper, units, sampler"});
  CheckMessage(error("samples: 10\nsamples: 20\n"), {"samples (line 2)", "key repeated"});
  CheckMessage(error("samples: 0\n"), {"samples (line 1)", "must be between 1 and 100000000"});
  CheckMessage(error("seed: -1\n"), {"seed (line 1)", "an integer >= 0"});
  CheckMessage(error("mu: .nan\n"), {"mu (line 1)", "finite number"});
  CheckMessage(error("gravity: [0, 0]\n"), {"gravity (line 1)", "3 numbers"});
  CheckMessage(error("score: best\n"),
               {"score", "'best'", "expected min_radius, volume or epsilon"});
  CheckMessage(error("[1, 2]\n"), {"expected a mapping"});
  CheckMessage(error("samples: [1\n"), {"YAML syntax error"});
  CheckMessage(InputErrorOf([&] {
                 PlanSetup setup;
                 ReadPlanConfig(dir.path("missing.yaml"), &setup);
               }),
               {"missing.yaml", "not found"});
}

TEST_CASE("plan config: RunConfigJson leaves out what does not change the grasps") {
  const PlanSetup setup = SetupOf({{"threads", "2"}});
  const Json config = RunConfigJson(setup, ResolvePlanSetup(setup), "1.2.3");
  CHECK(config["version"] == "1.2.3");
  CHECK_FALSE(config["params"].contains("threads"));
  CHECK_FALSE(config["params"].contains("config"));
  CHECK(config["params"]["samples"] == 500);
  CHECK(config["gripper"].get<std::string>().find("name: panda") == 0);
}

}  // namespace
}  // namespace grasp::io
