// End-to-end tests of `grasp validate`: the real binary on plans of the shipped objects, and
// bad inputs (one line, exit code 2, no output file).

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>

#include "apps/cli_test.h"
#include "io/urdf_fixtures.h"
#include "test_common.h"

namespace {

/// Trials shortened for the tests: one oscillation per shake axis, a faster push.
constexpr const char* kQuick = "--shake-cycles 1 --push-rate 20 --quiet";

/// Plans `mesh` (with `extra` options) into in/plan.json and returns its path.
std::string PlanOf(const Scratch& scratch, const std::string& mesh, const std::string& extra) {
  const std::string path = scratch.in("plan.json");
  const Run run = RunGrasp(scratch, "plan --mesh " + Quote(grasp::testing::SourceFile(mesh)) +
                                        " --samples 40 --top 2 --threads 1 --quiet --out " +
                                        Quote(path) + " " + extra);
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  return path;
}

void CheckRejected(const Scratch& scratch, const std::string& args, const std::string& expected) {
  const Run run = RunGrasp(scratch, "validate " + args + " --out " + Quote(scratch.out("v.json")));
  INFO("args: " << args);
  grasp::apps::testing::CheckErrorLine(run, "grasp validate: error: ", expected);
  CHECK(scratch.OutFiles().empty());
}

}  // namespace

TEST_CASE("grasp validate: the Panda holds the can, and every documented field is written",
          "[apps][validate]") {
  Scratch scratch;
  const std::string plan = PlanOf(scratch, "data/can.obj", "");
  const Run run = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --top 1 " + kQuick +
                                        " --out " + Quote(scratch.out("v.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("v.json")));
  REQUIRE(doc["validations"].size() == 1);
  const json& v = doc["validations"][0];
  for (const char* key : {"rank", "hold_success", "breaking_force", "predicted_force",
                          "force_ratio", "max_penetration", "sim_seconds", "wall_seconds"}) {
    CHECK(v.contains(key));
  }
  for (const char* key : {"min_radius", "epsilon", "volume"}) CHECK(doc["spearman"].contains(key));
  CHECK(doc.contains("hold_success_rate"));
  CHECK(doc["objects"][0]["collision"] == "convex_hull");
  CHECK(v["status"] == "ok");
  CHECK(v["hold_success"] == true);
  CHECK(v["max_penetration"].get<double>() < 0.001);
  CHECK(v["predicted_force"].get<double>() > 0.0);
}

TEST_CASE("grasp validate: URDF jaws (Robotiq 2F-85, Franka hand) hold the can",
          "[apps][validate][urdf]") {
  GRASP_REQUIRE_SHARED(robotiq, "grippers/robotiq_2f85/robotiq_2f85.urdf");
  for (const char* config :
       {"configs/grippers/robotiq_2f85.yaml", "configs/grippers/franka_hand_urdf.yaml"}) {
    Scratch scratch;
    const std::string plan =
        PlanOf(scratch, "data/can.obj", "--gripper " + Quote(grasp::testing::SourceFile(config)));
    const Run run = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --top 1 " + kQuick +
                                          " --out " + Quote(scratch.out("v.json")));
    INFO(config << ": " << run.err);
    REQUIRE(run.code == 0);
    const json v = json::parse(ReadFile(scratch.out("v.json")))["validations"][0];
    INFO(v.dump());
    CHECK(v["status"] == "ok");
    CHECK(v["hold_success"] == true);
    CHECK(v["settle_contacts"].get<int>() >= 3);
    // the pads are a compliant layer: they may compress up to its thickness (a push at the
    // can's rim that turns it loads one edge of a pad: 1.4 mm of the Franka's), no further
    const json params = json::parse(ReadFile(scratch.out("v.json")))["objects"][0]["params"];
    CHECK(v["settle_penetration"].get<double>() < 0.001);
    CHECK(v["max_penetration"].get<double>() < params["pad_thickness"].get<double>());
    CHECK(v["breaking_force"].is_number());
    // the motor's torque through the linkage (the Robotiq's four-bar) presses with grip_force;
    // within 10 %: the planned Robotiq grasp's object turns 15 degrees on its compliant pads
    // while settling, and the pads' normals turn with it (measured 216.7 N of 235 N)
    const double grip = json::parse(ReadFile(scratch.out("v.json")))["objects"][0]["grip_force"];
    CHECK(v["settle_normal_force"].get<double>() == Approx(grip).epsilon(0.1));
  }
}

TEST_CASE("grasp validate: the Allegro hand (URDF) closes its fingers' joints on the can",
          "[apps][validate][urdf][release_only]") {
  GRASP_REQUIRE_SHARED(allegro, "grippers/allegro_hand/allegro_hand_right.urdf");
  Scratch scratch;
  const std::string plan = scratch.in("plan.json");
  const Run planned_run = RunGrasp(
      scratch, "plan --mesh " + Quote(grasp::testing::SourceFile("data/can.obj")) + " --gripper " +
                   Quote(grasp::testing::SourceFile("configs/grippers/allegro_right.yaml")) +
                   " --samples 120 --top 3 --threads 1 --quiet --out " + Quote(plan));
  REQUIRE(planned_run.code == 0);
  // the Allegro has no grip force of its own
  CheckRejected(scratch, "--plan " + Quote(plan), "no grip_force");
  const Run run =
      RunGrasp(scratch, "validate --plan " + Quote(plan) + " --grip-force 20 " + kQuick +
                            " --threads 1 --out " + Quote(scratch.out("v.json")));
  INFO(run.err);
  REQUIRE(run.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("v.json")));
  const json planned = json::parse(ReadFile(plan))["grasps"];
  REQUIRE(planned.size() == 3);  // --top 3
  REQUIRE(doc["validations"].size() == planned.size());
  int held = 0;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const json& v = doc["validations"][i];
    INFO(v.dump());
    // the fingers with a planned contact close: the thumb and 2 or 3 others
    std::set<int> closing;
    for (const json& c : planned[i]["contacts"]) {
      const std::string link = c["link"];
      closing.insert(std::stoi(link.substr(5)) / 4);  // link_N.0[_tip]: finger N / 4
    }
    CHECK(closing.size() >= 3);
    // the simulated squeeze: the fingers' joint motors press with about the grip force, less
    // where a fingertip meets the can at a slant (measured 15.1 to 20.2 N)
    CHECK(v["settle_normal_force"].get<double>() > 0.7 * 20.0);
    CHECK(v["settle_normal_force"].get<double>() < 1.1 * 20.0);
    CHECK(v["max_penetration"].get<double>() < 0.001);
    CHECK(v["status"] == "ok");
    CHECK(v["settle_distance"].get<double>() < 0.005);
    held += v["hold_success"].get<bool>() ? 1 : 0;
  }
  // most hold: ranks 0 and 2 (measured); rank 1 slips in the shake
  CHECK(held >= 2);
  // the same numbers on 1 and 2 threads (one model per grasp)
  const Run two =
      RunGrasp(scratch, "validate --plan " + Quote(plan) + " --grip-force 20 " + kQuick +
                            " --threads 2 --out " + Quote(scratch.out("v2.json")));
  REQUIRE(two.code == 0);
  json a = doc["validations"], b = json::parse(ReadFile(scratch.out("v2.json")))["validations"];
  for (json* runs : {&a, &b}) {
    for (json& v : *runs) v.erase("wall_seconds");
  }
  REQUIRE(a.size() == 3);  // not two empty arrays
  CHECK(a == b);
}

TEST_CASE("grasp validate: a jaw of collision meshes (the Franka hand's) holds the can",
          "[apps][validate][urdf]") {
  GRASP_REQUIRE_SHARED(franka, "grippers/franka_hand/franka_hand.urdf");
  Scratch scratch;
  const std::string plan = PlanOf(
      scratch, "data/can.obj",
      "--gripper " + Quote(grasp::testing::SourceFile("configs/grippers/franka_hand_mesh.yaml")));
  const Run run = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --top 1 " + kQuick +
                                        " --out " + Quote(scratch.out("v.json")));
  INFO(run.err);
  REQUIRE(run.code == 0);
  const json v = json::parse(ReadFile(scratch.out("v.json")))["validations"][0];
  INFO(v.dump());
  CHECK(v["status"] == "ok");
  CHECK(v["hold_success"] == true);
  // the compliant pads (a 2 mm layer) press in deeper where the load tilts onto an edge
  CHECK(v["max_penetration"].get<double>() < 0.002);
  CHECK(v["breaking_force"].is_number());
}

TEST_CASE("grasp validate: the same plan gives the same numbers with 1 and 2 threads",
          "[apps][validate]") {
  Scratch scratch;
  const std::string plan = PlanOf(scratch, "data/box_2x2x5.obj", "--units cm");
  json runs[2];
  for (int t = 1; t <= 2; ++t) {
    const std::string out = scratch.out("v" + std::to_string(t) + ".json");
    const Run run = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --shake-cycles 0 " +
                                          "--push-rate 40 --quiet --threads " + std::to_string(t) +
                                          " --out " + Quote(out));
    INFO("stderr: " << run.err);
    REQUIRE(run.code == 0);
    runs[t - 1] = json::parse(ReadFile(out));
  }
  // the plan's two grasps, both simulated on both runs
  REQUIRE(runs[0]["validations"].size() == 2);
  REQUIRE(runs[1]["validations"].size() == 2);
  for (std::size_t i = 0; i < runs[0]["validations"].size(); ++i) {
    for (const char* key :
         {"hold_success", "hold_distance", "breaking_force", "max_penetration", "sim_seconds"}) {
      CHECK(runs[0]["validations"][i][key] == runs[1]["validations"][i][key]);
    }
  }
}

TEST_CASE("grasp validate: Ctrl-C keeps the grasps simulated and exits 130 (issue 25)",
          "[apps][validate]") {
  Scratch scratch;
  const std::string plan = scratch.in("plan.json");
  REQUIRE(RunGrasp(scratch, "plan --mesh " + Quote(grasp::testing::SourceFile("data/can.obj")) +
                                " --samples 300 --top 12 --threads 1 --quiet --out " + Quote(plan))
              .code == 0);
  const std::string quick =
      "--plan " + Quote(plan) + " --shake-cycles 0 --push-rate 40 " + "--threads 1 --quiet --out ";
  const Run whole = RunGrasp(scratch, "validate " + quick + Quote(scratch.out("whole.json")));
  REQUIRE(whole.code == 0);
  const json all = json::parse(ReadFile(scratch.out("whole.json")));
  REQUIRE(all["validations"].size() == 12);
  CHECK(all["interrupted"] == false);

  // interrupted after a while: longer waits under load, until some but not all are kept
  std::size_t kept = 0;
  for (const int ms : {1500, 4000, 10000}) {
    const std::string out = scratch.out("cut.json"), err = scratch.root("err.txt");
    const pid_t pid = Spawn({"validate", "--plan", plan, "--shake-cycles", "0", "--push-rate", "40",
                             "--threads", "1", "--quiet", "--out", out},
                            err);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    INFO("waited " << ms << " ms; stderr: " << ReadFile(err));
    REQUIRE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 0) break;  // finished before the signal: nothing to check
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(ReadFile(err).find("interrupted by SIGINT: kept the") != std::string::npos);
    const json cut = json::parse(ReadFile(out));
    CHECK(cut["interrupted"] == true);
    CHECK(cut["objects"][0]["interrupted"] == true);
    kept = cut["validations"].size();
    CHECK(kept < 12);
    // each kept grasp is simulated as in the whole run
    for (const json& v : cut["validations"]) {
      const json& same = all["validations"][v["rank"].get<int>()];
      for (const char* key : {"rank", "hold_success", "hold_distance", "breaking_force",
                              "max_penetration", "sim_seconds"}) {
        CHECK(v[key] == same[key]);
      }
    }
    if (kept > 0) break;
  }
  CHECK(kept > 0);
}

TEST_CASE("grasp validate: every completed object of a database", "[apps][validate]") {
  Scratch scratch;
  std::filesystem::create_directories(scratch.in("objects"));
  std::filesystem::copy_file(grasp::testing::SourceFile("data/can.obj"),
                             scratch.in("objects/can.obj"));
  const std::string db = Quote(scratch.out("grasps.db"));
  const Run build = RunGrasp(scratch, "db build --quiet --meshes " + Quote(scratch.in("objects")) +
                                          " --db " + db + " --samples 40 --top 2");
  INFO("stderr: " << build.err);
  REQUIRE(build.code == 0);
  const std::string out = scratch.out("v.json");
  const Run run = RunGrasp(scratch, "validate --db " + db +
                                        " --object can --top 1 --shake-cycles 1 --push-rate 20 "
                                        "--out " +
                                        Quote(out));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  CHECK(run.out.find("stored the validations in") != std::string::npos);
  const json doc = json::parse(ReadFile(out));
  REQUIRE(doc["objects"].size() == 1);
  CHECK(doc["objects"][0]["name"] == "can");
  CHECK(doc["validations"].size() == 1);
  CHECK(doc["validations"][0]["hold_success"] == true);

  // the database now holds the validation with its grasp (rank 0, not rank 1)
  const Run query = RunGrasp(scratch, "db query --db " + db + " --object can");
  REQUIRE(query.code == 0);
  const json grasps = json::parse(query.out)[0]["grasps"];
  REQUIRE(grasps.size() == 2);
  REQUIRE(grasps[0].contains("validation"));
  CHECK_FALSE(grasps[1].contains("validation"));
  json stored = grasps[0]["validation"];
  CHECK(stored["setup"]["mass"] == doc["objects"][0]["mass"]);
  CHECK(stored["validated"].get<std::string>().size() == 20);
  stored.erase("setup");
  stored.erase("validated");
  CHECK(stored == doc["validations"][0]);

  // the database's report shows it
  const Run report =
      RunGrasp(scratch, "report --quiet --db " + db + " --out " + Quote(scratch.out("report")));
  REQUIRE(report.code == 0);
  const std::string held = doc["validations"][0]["hold_success"] == true ? "1" : "0";
  CHECK(ReadFile(scratch.out("report/index.html")).find("<td>" + held + " of 1</td>") !=
        std::string::npos);

  // --no-store leaves the database as it was; validating again replaces
  const Run again = RunGrasp(scratch, "validate --db " + db +
                                          " --top 2 --no-store --shake-cycles 1 --push-rate 20 "
                                          "--out " +
                                          Quote(out));
  REQUIRE(again.code == 0);
  CHECK(again.out.find("2 grasps of 1 object validated") != std::string::npos);
  CHECK(again.out.find("stored") == std::string::npos);
  const Run requery = RunGrasp(scratch, "db query --db " + db + " --object can");
  CHECK_FALSE(json::parse(requery.out)[0]["grasps"][1].contains("validation"));

  // a database this process cannot write: refused before any simulation, with one line
  // naming it (root writes everywhere: run as nobody)
  std::string runner;
  if (geteuid() == 0) {
    if (std::system("command -v setpriv > /dev/null") != 0) {
      GRASP_NOT_CHECKED("the unwritable database: setpriv is missing");
    } else {
      runner = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    }
  } else {
    std::filesystem::permissions(scratch.out("grasps.db"), std::filesystem::perms::owner_write,
                                 std::filesystem::perm_options::remove);
  }
  if (geteuid() != 0 || !runner.empty()) {
    std::filesystem::permissions(
        scratch.root(""), std::filesystem::perms::others_exec | std::filesystem::perms::others_read,
        std::filesystem::perm_options::add);
    Run locked;
    const std::string out_file = scratch.root("locked_stdout.txt");
    const std::string err_file = scratch.root("locked_stderr.txt");
    const int status =
        std::system((runner + Quote(GRASP_BINARY) + " validate --db " + db + " --top 1 " + kQuick +
                     " > " + Quote(out_file) + " 2> " + Quote(err_file) + " < /dev/null")
                        .c_str());
    locked.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    locked.out = ReadFile(out_file);
    locked.err = ReadFile(err_file);
    grasp::apps::testing::CheckErrorLine(locked, "grasp validate: error: ", "cannot write");
    CHECK(locked.err.find("grasps.db") != std::string::npos);
    CHECK(locked.out.empty());  // no validation was printed
    if (geteuid() != 0) {
      std::filesystem::permissions(scratch.out("grasps.db"), std::filesystem::perms::owner_write,
                                   std::filesystem::perm_options::add);
    }
  }

  // an object the database does not hold
  const Run missing = RunGrasp(scratch, "validate --db " + db + " --object nothing --quiet");
  grasp::apps::testing::CheckErrorLine(missing, "grasp validate: error: ", "no completed object");
}

TEST_CASE("grasp validate --directions: a further push per direction at its worst vertex",
          "[apps][validate]") {
  Scratch scratch;
  const std::string plan = PlanOf(scratch, "data/can.obj", "");
  const std::string out = scratch.out("v.json");
  const Run run =
      RunGrasp(scratch, "validate --plan " + Quote(plan) + " --top 1 --directions grid:90 " +
                            kQuick + " --out " + Quote(out));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json v = json::parse(ReadFile(out))["validations"][0];
  REQUIRE(v["status"] == "ok");
  // the same directions and S as `grasp eval` of the grasp's contacts with the plan's mu
  const json doc = json::parse(ReadFile(plan));
  json contacts;
  contacts["contacts"] = doc["grasps"][0]["contacts"];
  const std::string contacts_file = scratch.Write("contacts.json", contacts.dump());
  const Run eval =
      RunGrasp(scratch, "eval --mesh " + Quote(grasp::testing::SourceFile("data/can.obj")) +
                            " --contacts " + Quote(contacts_file) +
                            " --directions grid:90 --json " + Quote(scratch.out("e.json")));
  REQUIRE(eval.code == 0);
  const json surface = json::parse(ReadFile(scratch.out("e.json")))["surface"];
  const double grip_force = doc["gripper"]["grip_force"].get<double>();
  std::size_t finite = 0;
  for (const json& r : surface["radius"]) finite += r.is_number() ? 1 : 0;
  REQUIRE(finite > 0);
  REQUIRE(v["pushes"].size() == finite);
  for (const json& push : v["pushes"]) {
    INFO(push.dump());
    bool found = false;
    for (std::size_t d = 0; d < surface["radius"].size(); ++d) {
      const json& u = surface["directions"][d];
      double distance = 0.0;
      for (int k = 0; k < 3; ++k) {
        distance += std::abs(u[k].get<double>() - push["direction"][k].get<double>());
      }
      if (distance > 1e-9) continue;
      found = true;
      CHECK(push["predicted_force"].get<double>() ==
            Approx(surface["radius"][d].get<double>() * grip_force).epsilon(1e-9));
    }
    CHECK(found);
    CHECK(push["vertex"].get<int>() >= 0);
    CHECK(push.contains("slip_distance"));
    // a push that slipped has its ratio
    CHECK(push["breaking_force"].is_number() == push["force_ratio"].is_number());
  }
  // without --directions: none
  const Run plain = RunGrasp(
      scratch, "validate --plan " + Quote(plan) + " --top 1 " + kQuick + " --out " + Quote(out));
  REQUIRE(plain.code == 0);
  CHECK(json::parse(ReadFile(out))["validations"][0]["pushes"].empty());
}

TEST_CASE("grasp validate: bad input is one line, exit code 2 and no output", "[apps][validate]") {
  Scratch scratch;
  CheckRejected(scratch, "--plan " + Quote(scratch.in("missing.json")), "missing.json");
  CheckRejected(scratch, "", "give either --plan or --db");
  CheckRejected(scratch, "--plan x.json --directions grid:5", "2522 directions");
  CheckRejected(scratch, "--plan x.json --directions grid:7", "--directions 'grid:7'");
  const std::string plan = PlanOf(scratch, "data/box_2x2x5.obj", "--units cm");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --density -5", "--density");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --density abc", "--density");
  CheckRejected(scratch,
                "--plan " + Quote(plan) + " --object-parts " + Quote(scratch.in("nothing.obj")),
                "no such file");
  // a flat part is no convex piece
  const std::string flat =
      scratch.Write("flat.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --object-parts " + Quote(flat), "flat");
  // a contact-set plan has no gripper poses
  const Run contact_set =
      RunGrasp(scratch, "plan --mesh " + Quote(grasp::testing::SourceFile("data/box_2x2x5.obj")) +
                            " --sampler contact_set --samples 40 --top 1 --quiet --out " +
                            Quote(scratch.in("contact_set.json")));
  REQUIRE(contact_set.code == 0);
  CheckRejected(scratch, "--plan " + Quote(scratch.in("contact_set.json")), "contact_set");
  // the output is not an input
  const Run self =
      RunGrasp(scratch, "validate --plan " + Quote(plan) + " --quiet --out " + Quote(plan));
  grasp::apps::testing::CheckErrorLine(self, "grasp validate: error: ", "is also an input");
  // a plan without grasps
  json doc = json::parse(ReadFile(plan));
  doc["grasps"] = json::array();
  const std::string empty = scratch.Write("empty.json", doc.dump());
  CheckRejected(scratch, "--plan " + Quote(empty), "no grasps");
  // masses files: a bad line (file:line), an object they do not list, both --mass and --masses
  const std::string bad = scratch.Write("bad.csv", "name,kg\nbox_2x2x5,heavy\n");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --masses " + Quote(bad),
                bad + ":2: mass 'heavy' of 'box_2x2x5' is not a positive number of kg");
  const std::string other = scratch.Write("other.csv", "011_banana,0.066\n");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --masses " + Quote(other),
                "lists no mass for 'box_2x2x5'");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --mass 1 --masses " + Quote(other),
                "give --mass or --masses, not both");
  // legal options that would simulate for hours (issue 25): refused before any trial
  CheckRejected(scratch,
                "--plan " + Quote(plan) + " --grip-force 100 --push-rate 0.01 --max-push 100",
                "steps of 5e-04 s; at most 1000000: raise --push-rate");
}

TEST_CASE("grasp validate: edited or stale plans are refused before simulating (issue 25)",
          "[apps][validate][hostile]") {
  Scratch scratch;
  // a plan of the URDF slide jaw: poses, joints and scores to spoil one at a time
  scratch.Write("slide_jaw.urdf", grasp::testing::SlideJawUrdf());
  scratch.Write("slide.yaml", grasp::testing::SlideJawYaml());
  const std::string plan =
      PlanOf(scratch, "data/can.obj", "--gripper " + Quote(scratch.in("slide.yaml")));
  const json doc = json::parse(ReadFile(plan));
  REQUIRE(doc["grasps"][0].contains("joints"));
  const auto spoiled = [&](const std::string& name, const std::function<void(json*)>& edit) {
    json copy = doc;
    edit(&copy);
    return "--plan " + Quote(scratch.Write(name, copy.dump())) + " " + kQuick;
  };
  const auto rows = [](json* d) -> json& { return (*d)["grasps"][0]["pose"]["matrix"]; };
  // poses that are not rotations were simulated (54 mm penetration reported as a result)
  CheckRejected(scratch,
                spoiled("scaled.json",
                        [&](json* d) {
                          for (int i = 0; i < 3; ++i)
                            for (int j = 0; j < 3; ++j)
                              rows(d)[i][j] = 2.0 * rows(d)[i][j].get<double>();
                        }),
                "grasps[0]: pose: not a rigid motion: its rotation part is scaled or skewed");
  CheckRejected(
      scratch,
      spoiled("skewed.json", [&](json* d) { rows(d)[0][1] = rows(d)[0][1].get<double>() + 0.1; }),
      "scaled or skewed");
  CheckRejected(scratch,
                spoiled("mirrored.json",
                        [&](json* d) {
                          for (int j = 0; j < 4; ++j) rows(d)[0][j] = -rows(d)[0][j].get<double>();
                        }),
                "grasps[0]: pose: not a rigid motion: its rotation part mirrors (determinant -1");
  CheckRejected(scratch,
                spoiled("zero.json",
                        [&](json* d) {
                          for (int i = 0; i < 4; ++i)
                            for (int j = 0; j < 4; ++j) rows(d)[i][j] = 0.0;
                        }),
                "its bottom row is 0 0 0 0, not 0 0 0 1");
  CheckRejected(scratch, spoiled("bottom.json", [&](json* d) { rows(d)[3][0] = 0.5; }),
                "its bottom row is 0.5 0 0 1, not 0 0 0 1");
  CheckRejected(
      scratch,
      spoiled("pregrasp.json", [&](json* d) { (*d)["grasps"][0]["pregrasp_pose"][1][1] = 3.0; }),
      "grasps[0]: pregrasp_pose: not a rigid motion");
  // joints far outside their limits (0 .. 0.04 m), a negative min_radius
  CheckRejected(
      scratch,
      spoiled("joints.json", [&](json* d) { (*d)["grasps"][0]["joints"]["left_slide"] = 5.0; }),
      "grasps[0]: joints.left_slide: 5 m is outside the joint's limits [0, 0.04]");
  CheckRejected(
      scratch,
      spoiled("radius.json", [&](json* d) { (*d)["grasps"][0]["metrics"]["min_radius"] = -1.0; }),
      "grasps[0]: metrics.min_radius: -1 is not a radius");
  // unknown units, a mesh swapped for another object's
  CheckRejected(scratch,
                spoiled("km.json", [&](json* d) { (*d)["object"]["mesh"]["units"] = "km"; }),
                "object.mesh.units: \"km\" is not a unit (auto, m, cm, mm)");
  CheckRejected(scratch,
                spoiled("swapped.json",
                        [&](json* d) {
                          (*d)["object"]["mesh"]["path"] =
                              grasp::testing::SourceFile("data/box_2x2x5.obj");
                        }),
                "the plan recorded " + doc["object"]["mesh"]["vertices"].dump() +
                    " (the file changed, or is another object's): plan it again");
  // an empty --directions, a negative --top (printed DBL_MAX in full)
  CheckRejected(scratch, "--plan " + Quote(plan) + " --directions ''", "--directions");
  CheckRejected(scratch, "--plan " + Quote(plan) + " --directions ''", "is empty");
  const Run top = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --top -1");
  grasp::apps::testing::CheckErrorLine(top, "grasp validate: error: ", "--top");
  CHECK(top.err.size() < 120);
  // the unspoiled plan still validates
  const Run good = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --top 1 " + kQuick +
                                         " --out " + Quote(scratch.out("v.json")));
  INFO(good.err);
  CHECK(good.code == 0);
}

TEST_CASE("grasp validate --masses: the object's mass comes from the file", "[apps][validate]") {
  Scratch scratch;
  const std::string plan = PlanOf(scratch, "data/box_2x2x5.obj", "--units cm");
  const std::string masses = scratch.Write("m.csv", "# test\nbox_2x2x5,0.0123\n");
  const Run run =
      RunGrasp(scratch, "validate --plan " + Quote(plan) + " --masses " + Quote(masses) +
                            " --top 1 --shake-cycles 0 " + "--push-bisections 0 --quiet --out " +
                            Quote(scratch.out("v.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("v.json")));
  CHECK(doc["objects"][0]["mass"].get<double>() == Approx(0.0123).epsilon(1e-12));
  CHECK(doc["objects"][0]["params"]["mass"].get<double>() == 0.0123);
}

TEST_CASE(
    "grasp validate: a plan ranked with a mass simulates that mass, and says when told "
    "another",
    "[apps][validate]") {
  Scratch scratch;
  const std::string plan = PlanOf(scratch, "data/box_2x2x5.obj", "--units cm --mass 0.2");
  const std::string quick = " --top 1 --shake-cycles 0 --push-bisections 0 --out ";
  Run run =
      RunGrasp(scratch, "validate --plan " + Quote(plan) + quick + Quote(scratch.out("a.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  CHECK(run.err.find("warning") == std::string::npos);
  json doc = json::parse(ReadFile(scratch.out("a.json")));
  CHECK(doc["objects"][0]["mass"].get<double>() == 0.2);
  // another mass: simulated, with a warning that the predictions assume the plan's weight
  run = RunGrasp(scratch, "validate --plan " + Quote(plan) + " --mass 0.5" + quick +
                              Quote(scratch.out("b.json")));
  REQUIRE(run.code == 0);
  CHECK(run.err.find("the plan ranked with a mass of 0.2 kg and the trials simulate 0.5 kg") !=
        std::string::npos);
  doc = json::parse(ReadFile(scratch.out("b.json")));
  CHECK(doc["objects"][0]["mass"].get<double>() == 0.5);
}
