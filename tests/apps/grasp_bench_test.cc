// End-to-end tests of `grasp bench`: the real binary on the shipped objects, checked against
// `grasp plan` with the same configs, and on bad inputs.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_test.h"
#include "test_common.h"

namespace {

/// The two configs of the tiny runs: the Panda's antipodal sampler and the three-finger hand.
struct TinyBench {
  std::string jaw, hand, list;
};

TinyBench WriteTinyBench(const Scratch& scratch) {
  TinyBench b;
  b.jaw = scratch.Write("jaw.yaml", "gripper: panda\nsamples: 30\ntop: 5\nseed: 4\nthreads: 1\n");
  b.hand = scratch.Write("hand.yaml",
                         "gripper: hand3\nsampler: multi_finger\nsamples: 30\ntop: 5\n"
                         "score: epsilon\n");
  // a list file with a comment, naming the meshes relative to it
  const fs::path data = fs::relative(grasp::testing::SourceFile("data"), scratch.in(""));
  b.list = scratch.Write("objects.txt", "# two meshes in meters\n" + (data / "can.obj").string() +
                                            "\n" + (data / "bracket.obj").string() + "\n");
  return b;
}

std::string Configs(const TinyBench& b) {
  return "--config " + Quote(b.jaw) + " --config " + Quote(b.hand);
}

/// Checks a bad input: exit code 2, one error line naming `expected`, no output file.
void CheckRejected(const Scratch& scratch, const std::string& args, const std::string& expected) {
  const Run run = RunGrasp(scratch, "bench " + args + " --json " + Quote(scratch.out("b.json")) +
                                        " --csv " + Quote(scratch.out("b.csv")) + " --html " +
                                        Quote(scratch.out("b.html")));
  INFO("args: " << args << "\nstderr: " << run.err);
  grasp::apps::testing::CheckErrorLine(run, "grasp bench: error: ", expected);
  CHECK(run.out.empty());
  CHECK(scratch.OutFiles().empty());
}

}  // namespace

TEST_CASE("grasp bench: one result per config and object, as grasp plan plans them",
          "[apps][bench]") {
  Scratch scratch;
  const TinyBench b = WriteTinyBench(scratch);
  const Run run = RunGrasp(
      scratch, "bench --objects " + Quote(b.list) + " " + Configs(b) +
                   " --threads 2 --quiet --json " + Quote(scratch.out("b.json")) + " --csv " +
                   Quote(scratch.out("b.csv")) + " --html " + Quote(scratch.out("b.html")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("b.json")));
  for (const char* key : {"grasp_version", "command_line", "machine", "repeats", "configs",
                          "objects", "results", "aggregates"}) {
    CHECK(doc.contains(key));
  }
  CHECK(doc["machine"]["cores"].get<int>() >= 1);
  CHECK(doc["machine"]["threads_used"] == 2);
  CHECK(doc["command_line"].get<std::string>().find("bench --objects") != std::string::npos);
  REQUIRE(doc["configs"].size() == 2);
  CHECK(doc["configs"][0]["name"] == "jaw");
  CHECK(doc["configs"][0]["params"]["samples"] == 30);
  CHECK(doc["configs"][0]["params"]["threads"] == 2);  // --threads wins over the config
  CHECK(doc["configs"][1]["params"]["sampler"] == "multi_finger");
  REQUIRE(doc["results"].size() == 4);
  REQUIRE(doc["aggregates"].size() == 2);

  const std::vector<std::string> configs = {b.jaw, b.hand};
  const std::vector<std::string> objects = {"can", "bracket"};
  for (std::size_t i = 0; i < doc["results"].size(); ++i) {
    const json& r = doc["results"][i];
    INFO("result " << i);
    CHECK(r["config"] == (i < 2 ? "jaw" : "hand"));
    CHECK(r["object"].get<std::string>().find(objects[i % 2]) != std::string::npos);
    CHECK(r["status"] == "ok");
    REQUIRE(r["runs"].size() == 1);
    const json& run0 = r["runs"][0];
    for (const char* key :
         {"candidates_per_second", "collision_free_rate", "force_closure_rate",
          "first_force_closure_seconds", "best_min_radius", "mean_min_radius", "best_volume",
          "mean_volume", "best_epsilon", "mean_epsilon", "diversity", "tau_min_radius_volume",
          "tau_min_radius_epsilon", "tau_volume_epsilon"}) {
      CHECK(run0.contains(key));
      CHECK(r["stats"][key].contains("mean"));
      CHECK(r["stats"][key].contains("std"));
    }

    // grasp plan with the same config (and, as the bench, no pruning) gives the same counts
    // and scores
    const std::string plan_out = scratch.root("plan.json");
    const Run plan = RunGrasp(scratch, "plan --mesh " + Quote(r["mesh"].get<std::string>()) +
                                           " --config " + Quote(configs[i / 2]) +
                                           " --no-prune --quiet --out " + Quote(plan_out));
    REQUIRE(plan.code == 0);
    const json p = json::parse(ReadFile(plan_out));
    CHECK(run0["seed"] == p["params"]["seed"]);
    CHECK(run0["candidates"] == p["stats"]["candidates"]);
    CHECK(run0["collision_free"] == p["stats"]["collision_free"]);
    CHECK(run0["force_closure"] == p["stats"]["force_closure"]);
    CHECK(run0["kept"] == p["grasps"].size());
    REQUIRE(run0["scores"].size() == p["grasps"].size());
    double best_radius = -1, best_epsilon = -1;
    for (std::size_t g = 0; g < p["grasps"].size(); ++g) {
      CHECK(run0["scores"][g] == p["grasps"][g]["score"]);
      best_radius =
          std::max(best_radius, p["grasps"][g]["metrics"]["min_radius_exact"].get<double>());
      best_epsilon = std::max(best_epsilon, p["grasps"][g]["metrics"]["epsilon"].get<double>());
    }
    if (!p["grasps"].empty()) {
      CHECK(run0["best_min_radius"].get<double>() == best_radius);
      CHECK(run0["best_epsilon"].get<double>() == best_epsilon);
    }
    if (p["grasps"].size() >= 2) {
      CHECK(std::abs(run0["tau_min_radius_epsilon"].get<double>()) <= 1.0);
      CHECK(run0["diversity"].get<double>() > 0.0);
    }
  }

  // the CSV: the header, a row per config and object, an aggregate row per config
  std::istringstream csv(ReadFile(scratch.out("b.csv")));
  std::string line;
  std::getline(csv, line);
  CHECK(line.rfind("config,object,kind,status,error,runs,candidates,collision_free,"
                   "force_closure,candidates_per_second_mean,candidates_per_second_std",
                   0) == 0);
  CHECK(line.find("tau_volume_epsilon_std") != std::string::npos);
  std::vector<std::string> kinds;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string config, object, kind;
    std::getline(fields, config, ',');
    std::getline(fields, object, ',');
    std::getline(fields, kind, ',');
    kinds.push_back(kind);
  }
  CHECK(kinds ==
        std::vector<std::string>{"object", "object", "aggregate", "object", "object", "aggregate"});

  // the page: self-contained, a chart per statistic and the scatter, ready flag
  const std::string html = ReadFile(scratch.out("b.html"));
  CHECK(html.find("data-chart=\"bars\"") != std::string::npos);
  CHECK(html.find("data-chart=\"scatter\"") != std::string::npos);
  CHECK(html.find("data-bars=\"4\"") != std::string::npos);
  CHECK(html.find("class=\"bar\"") != std::string::npos);
  CHECK(html.find("document.body.dataset.ready = \"1\"") != std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find(" src=") == std::string::npos);
  CHECK(html.find("href=") == std::string::npos);

  // the table on stdout, also without --quiet's silence about the files
  CHECK(run.out.find("(all objects)") != std::string::npos);
  CHECK(run.out.find("cand/s") != std::string::npos);
}

TEST_CASE("grasp bench: repeats use seed, seed+1, ... and give a standard deviation",
          "[apps][bench]") {
  Scratch scratch;
  const TinyBench b = WriteTinyBench(scratch);
  const std::string list = scratch.Write("can.txt", grasp::testing::SourceFile("data/can.obj"));
  const Run ok =
      RunGrasp(scratch, "bench --objects " + Quote(list) + " --config " + Quote(b.jaw) +
                            " --repeats 2 --quiet --json " + Quote(scratch.out("r.json")));
  INFO("stderr: " << ok.err);
  REQUIRE(ok.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("r.json")));
  CHECK(doc["repeats"] == 2);
  const json& r = doc["results"][0];
  CHECK(r["object"] == "data/can");  // listed from outside the list's directory
  REQUIRE(r["runs"].size() == 2);
  CHECK(r["runs"][0]["seed"] == 4);
  CHECK(r["runs"][1]["seed"] == 5);
  CHECK(r["stats"]["force_closure_rate"]["n"] == 2);
  CHECK(r["stats"]["force_closure_rate"]["std"].is_number());
  CHECK(r["stats"]["candidates_per_second"]["std"].is_number());
  CHECK(ok.out.find("±") != std::string::npos);
}

TEST_CASE("grasp bench: a mesh that fails to load is reported, the others run", "[apps][bench]") {
  Scratch scratch;
  const TinyBench b = WriteTinyBench(scratch);
  fs::create_directories(scratch.in("objects/sub"));
  fs::copy_file(grasp::testing::SourceFile("data/can.obj"), scratch.in("objects/sub/can.obj"));
  scratch.Write("objects/broken.obj", "this is not a mesh\n");
  scratch.Write("objects/ignored.txt", "not a mesh extension\n");
  const Run run =
      RunGrasp(scratch, "bench --objects " + Quote(scratch.in("objects")) + " --ext obj --config " +
                            Quote(b.jaw) + " --json " + Quote(scratch.out("f.json")) + " --csv " +
                            Quote(scratch.out("f.csv")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("f.json")));
  REQUIRE(doc["results"].size() == 2);
  CHECK(doc["results"][0]["object"] == "broken");
  CHECK(doc["results"][0]["status"] == "failed");
  CHECK(!doc["results"][0]["error"].get<std::string>().empty());
  CHECK(doc["results"][1]["object"] == "sub/can");
  CHECK(doc["results"][1]["status"] == "ok");
  CHECK(doc["aggregates"][0]["objects"] == 1);
  CHECK(doc["aggregates"][0]["failed"] == 1);
  CHECK(run.err.find("grasp bench: warning: object 'broken' failed") != std::string::npos);
  CHECK(ReadFile(scratch.out("f.csv")).find("broken,object,failed,") != std::string::npos);
  CHECK(run.out.find("failed: jaw / broken: ") != std::string::npos);
}

TEST_CASE("grasp bench --poses: another planner's grasps ranked beside the configs'",
          "[apps][bench][poses]") {
  Scratch scratch;
  const TinyBench b = WriteTinyBench(scratch);
  // "other": the jaw config's own plan of the can, read back as poses; no file for the bracket.
  // The list names the objects "data/can" and "data/bracket", so the files are other/data/*.
  fs::create_directories(scratch.in("other/data"));
  const std::string can = grasp::testing::SourceFile("data/can.obj");
  REQUIRE(RunGrasp(scratch, "plan --mesh " + Quote(can) + " --config " + Quote(b.jaw) +
                                " --quiet --out " + Quote(scratch.in("other/data/can.json")))
              .code == 0);
  const json plan = json::parse(ReadFile(scratch.in("other/data/can.json")));
  REQUIRE(plan["grasps"].size() >= 2);
  const Run run = RunGrasp(scratch, "bench --objects " + Quote(b.list) + " --config " +
                                        Quote(b.jaw) + " --poses " + Quote(scratch.in("other")) +
                                        " --json " + Quote(scratch.out("b.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json doc = json::parse(ReadFile(scratch.out("b.json")));
  REQUIRE(doc["configs"].size() == 2);
  CHECK(doc["configs"][1]["name"] == "other");
  CHECK(doc["configs"][1]["params"]["poses"] == scratch.in("other"));
  int checked = 0;
  for (const json& r : doc["results"]) {
    if (r["config"] != "other") continue;
    if (r["object"] == "data/bracket") {
      CHECK(r["status"] == "failed");
      CHECK_THAT(r["error"].get<std::string>(), Catch::Contains("bracket.json"));
      continue;
    }
    // the plan's grasps scored again: the same scores, best first, all in force closure
    REQUIRE(r["status"] == "ok");
    const json& run0 = r["runs"][0];
    CHECK(run0["candidates"] == plan["grasps"].size());
    CHECK(run0["force_closure_rate"] == 1.0);
    REQUIRE(run0["scores"].size() == plan["grasps"].size());
    for (std::size_t g = 0; g < plan["grasps"].size(); ++g) {
      CHECK(run0["scores"][g].get<double>() ==
            Approx(plan["grasps"][g]["score"].get<double>()).epsilon(1e-9));
    }
    CHECK(run0["best_min_radius"].get<double>() ==
          Approx(plan["grasps"][0]["metrics"]["min_radius_exact"].get<double>()).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked == 1);
  CHECK_THAT(run.err, Catch::Contains("no poses file"));
  fs::remove(scratch.out("b.json"));
  CheckRejected(scratch,
                "--objects " + Quote(b.list) + " --config " + Quote(b.jaw) + " --poses " +
                    Quote(scratch.in("nodir")),
                "not a directory");
}

TEST_CASE("grasp bench: bad input is one line, exit code 2 and no output", "[apps][bench]") {
  Scratch scratch;
  const TinyBench b = WriteTinyBench(scratch);
  const std::string objects = "--objects " + Quote(b.list);
  CheckRejected(scratch, objects, "--config");
  CheckRejected(scratch, "--config " + Quote(b.jaw), "--objects");
  CheckRejected(scratch, objects + " --config " + Quote(scratch.in("missing.yaml")),
                "missing.yaml");
  const std::string unknown = scratch.Write("unknown.yaml", "samples: 10\nsampels: 3\n");
  CheckRejected(scratch, objects + " " + Configs(b) + " --config " + Quote(unknown), "sampels");
  const std::string bad_value = scratch.Write("value.yaml", "samples: 0\n");
  CheckRejected(scratch, objects + " --config " + Quote(bad_value), "value.yaml");
  CheckRejected(scratch, objects + " --config " + Quote(bad_value),
                "samples (line 1): must be between 1 and 100000000");
  CheckRejected(scratch, "--objects " + Quote(scratch.in("nosuch")) + " " + Configs(b),
                "no such file or directory");
  CheckRejected(scratch, objects + " " + Configs(b) + " --repeats 0", "--repeats");
  CheckRejected(scratch, objects + " " + Configs(b) + " --ext ,", "--ext");
  CheckRejected(scratch, objects + " --config " + Quote(b.jaw) + " --config " + Quote(b.jaw),
                "named 'jaw'");
  const Run missing_dir = RunGrasp(scratch, "bench " + objects + " " + Configs(b) + " --json " +
                                                Quote(scratch.root("nodir/b.json")));
  CHECK(missing_dir.code == 2);
  CHECK(missing_dir.ErrLines().size() == 1);
}
