// End-to-end tests of `grasp eval --poses`: another planner's poses scored as ours are, the
// round trip through our own exports (plan JSON and the ACRONYM HDF5), validate and report
// taking the document unchanged, and bad input.

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/cli_test.h"
#include "test_common.h"

namespace {

std::string Can() { return Quote(grasp::testing::SourceFile("data/can.obj")); }

/// Plans the can with `gripper` into in/plan.json.
json PlanCan(const Scratch& scratch, const std::string& gripper) {
  const Run run = RunGrasp(scratch, "plan --mesh " + Can() + " --gripper " + gripper +
                                        " --samples 200 --top 5 --threads 1 --quiet --out " +
                                        Quote(scratch.in("plan.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  return json::parse(ReadFile(scratch.in("plan.json")));
}

/// `grasp eval --poses FILE` with `extra`, written to out/poses.json.
json EvalPoses(const Scratch& scratch, const std::string& file, const std::string& extra) {
  const Run run = RunGrasp(scratch, "eval --mesh " + Can() + " --poses " + Quote(file) + " " +
                                        extra + " --json " + Quote(scratch.out("poses.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  return json::parse(ReadFile(scratch.out("poses.json")));
}

/// Every grasp of `plan` is in `poses` at its rank, with the same contacts and scores.
void CheckSameGrasps(const json& plan, const json& poses) {
  REQUIRE(poses["grasps"].size() == plan["grasps"].size());
  CHECK(poses["rejected_poses"].empty());
  for (std::size_t i = 0; i < plan["grasps"].size(); ++i) {
    INFO("grasp " << i);
    const json& a = plan["grasps"][i];
    const json& b = poses["grasps"][i];
    CHECK(b["rank"] == static_cast<int>(i));
    CHECK(b["status"] == "ok");
    REQUIRE(a["contacts"].size() == b["contacts"].size());
    for (std::size_t c = 0; c < a["contacts"].size(); ++c) {
      for (int k = 0; k < 3; ++k) {
        CHECK(std::abs(a["contacts"][c]["position"][k].get<double>() -
                       b["contacts"][c]["position"][k].get<double>()) < 1e-7);
      }
    }
    // a linkage's touch is solved to its tolerance from another starting joint value: the
    // Robotiq's contacts agree to 1e-7 m, its scores to 1e-5
    for (const char* key : {"min_radius_exact", "volume", "epsilon"}) {
      CHECK(b["metrics"][key].get<double>() ==
            Approx(a["metrics"][key].get<double>()).epsilon(1e-5));
    }
  }
}

}  // namespace

TEST_CASE("grasp eval --poses: a plan read back as poses gives its contacts and scores",
          "[apps][eval][poses]") {
  Scratch scratch;
  for (const std::string& gripper :
       {std::string("panda"), std::string("hand3"),
        Quote(grasp::testing::SourceFile("configs/grippers/robotiq_2f85.yaml"))}) {
    INFO("gripper " << gripper);
    if (gripper.find("robotiq") != std::string::npos &&
        !grasp::testing::SharedFile("grippers/robotiq_2f85/robotiq_2f85.urdf")) {
      continue;  // the Robotiq's URDF is in ../shared
    }
    const json plan = PlanCan(scratch, gripper);
    const json poses = EvalPoses(scratch, scratch.in("plan.json"), "--gripper " + gripper);
    CHECK(poses["source"]["format"] == "plan");
    CHECK(poses["source"]["frame"] == "grasp");
    CHECK(poses["gripper"]["name"] == plan["gripper"]["name"]);
    CheckSameGrasps(plan, poses);
  }
}

TEST_CASE("grasp eval --poses: our ACRONYM export read back in its hand frame",
          "[apps][eval][poses]") {
  Scratch scratch;
  fs::create_directories(scratch.in("objects"));
  fs::copy_file(grasp::testing::SourceFile("data/can.obj"), scratch.in("objects/can.obj"));
  const std::string db = scratch.in("grasps.sqlite");
  REQUIRE(RunGrasp(scratch, "db build --meshes " + Quote(scratch.in("objects")) + " --db " +
                                Quote(db) + " --samples 200 --top 5 --threads 1 --quiet")
              .code == 0);
  REQUIRE(RunGrasp(scratch, "db export --db " + Quote(db) + " --format acronym --out " +
                                Quote(scratch.in("h5")))
              .code == 0);
  REQUIRE(RunGrasp(scratch, "db export --db " + Quote(db) + " --format json --out " +
                                Quote(scratch.in("json")))
              .code == 0);
  const json plan = json::parse(ReadFile(scratch.in("json/can.json")));
  const json poses = EvalPoses(scratch, scratch.in("h5/can.h5"), "");
  CHECK(poses["source"]["format"] == "acronym_hdf5");
  CHECK(poses["source"]["frame"] == "acronym");
  CHECK(poses["source"]["tcp_offset"] == Approx(0.1034));
  CheckSameGrasps(plan, poses);

  // the same transforms taken as G's poses: the fingers sit 103.4 mm behind the can's grasps
  const json shifted = EvalPoses(scratch, scratch.in("h5/can.h5"), "--pose-frame grasp");
  int same = 0;
  for (const json& g : shifted["grasps"]) {
    const int rank = g["rank"];
    same += g["metrics"]["min_radius_exact"] == plan["grasps"][rank]["metrics"]["min_radius_exact"];
  }
  CHECK(same == 0);
}

TEST_CASE(
    "grasp eval --poses: poses that miss or collide are kept, and validate and report "
    "take the document",
    "[apps][eval][poses]") {
  Scratch scratch;
  const json plan = PlanCan(scratch, "panda");
  json good = plan["grasps"][0]["pose"]["matrix"];
  json away = good;
  away[0][3] = good[0][3].get<double>() + 1.0;  // a metre along x of O
  const std::string file = scratch.Write("poses.json", json{{"poses", {good, away}}}.dump());
  const json doc = EvalPoses(scratch, file, "--threads 1");
  REQUIRE(doc["grasps"].size() == 1);
  CHECK(doc["grasps"][0]["rank"] == 0);
  REQUIRE(doc["rejected_poses"].size() == 1);
  CHECK(doc["rejected_poses"][0]["rank"] == 1);
  CHECK(doc["rejected_poses"][0]["status"] == "too_few_contacts");
  CHECK(doc["rejected_poses"][0]["pose"]["matrix"] == away);
  CHECK(doc["stats"]["candidates"] == 2);
  CHECK(doc["stats"]["rejections"]["too_few_contacts"] == 1);

  const std::string poses = scratch.out("poses.json");
  const Run validate =
      RunGrasp(scratch, "validate --plan " + Quote(poses) + " --shake-cycles 1 --push-rate 20 " +
                            "--quiet --out " + Quote(scratch.out("v.json")));
  INFO("validate: " << validate.err);
  REQUIRE(validate.code == 0);
  const json v = json::parse(ReadFile(scratch.out("v.json")));
  REQUIRE(v["validations"].size() == 1);
  CHECK(v["validations"][0]["rank"] == 0);
  const Run report =
      RunGrasp(scratch, "report --plan " + Quote(poses) + " --validation " +
                            Quote(scratch.out("v.json")) + " --out " + Quote(scratch.out("pages")));
  INFO("report: " << report.err);
  CHECK(report.code == 0);
  CHECK(fs::exists(scratch.out("pages/index.html")));
}

TEST_CASE("grasp eval --poses: bad input is one line, exit 2, no output", "[apps][eval][poses]") {
  Scratch scratch;
  const std::string poses =
      scratch.Write("poses.json", "{\"poses\": [[[1,0,0,0],[0,1,0,0],[0,0,1,0.2],[0,0,0,1]]]}");
  const std::string contacts = Quote(grasp::testing::SourceFile("data/box_4contacts.json"));
  const std::string out = " --json " + Quote(scratch.out("r.json"));
  const std::string base = "eval --mesh " + Can() + " ";
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"--poses " + Quote(poses) + " --contacts " + contacts, "--contacts"},
      {"--pose-frame acronym --contacts " + contacts, "--pose-frame"},
      {"--gripper panda --contacts " + contacts, "--gripper"},
      {"", "--contacts"},
      {"--poses " + Quote(poses) + " --pose-frame hand", "--pose-frame 'hand'"},
      {"--poses " + Quote(poses) + " --surface-out " + Quote(scratch.out("s.ply")),
       "--surface-out"},
      {"--poses " + Quote(poses) + " --strict", "--strict"},
      {"--poses " + Quote(poses) + " --contact-tolerance 0.1", "--contact-tolerance"},
      {"--poses " + Quote(poses) + " --gripper nohand", "nohand"},
      {"--poses " + Quote(scratch.in("missing.npy")), "missing.npy"},
      {"--poses " + Quote(scratch.Write("bad.json",
                                        "{\"poses\": [[[2,0,0,0],[0,1,0,0],"
                                        "[0,0,1,0],[0,0,0,1]]]}")),
       "not a rigid motion"},
      {"--poses " + Quote(poses) + " --config " +
           Quote(scratch.Write("c.yaml", "sampler: contact_set\n")),
       "contact_set"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run run = RunGrasp(scratch, base + c.args + out);
    grasp::apps::testing::CheckErrorLine(run, "grasp eval: error: ", c.expected);
    CHECK(scratch.OutFiles().empty());
  }
}
