// End-to-end tests of `grasp db`: the real binary builds, interrupts, resumes, shards, merges,
// queries and exports databases of procedural objects (and two YCB objects when ../shared is
// present).

#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "apps/cli_test.h"
#include "geometry/shapes.h"
#include "mesh_files.h"
#include "test_common.h"

namespace {

/// `x` with every digit (std::to_string keeps 6 decimals, too few for small scores).
std::string FullPrecision(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

// planning options small enough for a quick test; the same for `grasp plan` and `grasp db`
const std::string kPlan = "--gripper panda --samples 60 --top 5 --seed 3";

using grasp::testing::WriteObj;

/// Procedural objects the Panda can grasp, in in/objects/ (names are the file stems).
std::vector<std::string> WriteObjects(const Scratch& scratch, int count) {
  using grasp::geometry::MakeBox;
  using grasp::geometry::MakeCylinder;
  using grasp::geometry::MakeLShape;
  fs::create_directories(scratch.in("objects/shapes"));
  const std::vector<std::pair<std::string, grasp::geometry::TriangleMesh>> all = {
      {"box", MakeBox(Eigen::Vector3d(0.05, 0.06, 0.1))},
      {"cylinder", MakeCylinder(0.03, 0.1, 24)},
      {"shapes/lshape", MakeLShape(Eigen::Vector3d(0.03, 0.1, 0.02))},
      {"flat_box", MakeBox(Eigen::Vector3d(0.03, 0.12, 0.08))},
      {"thin_cylinder", MakeCylinder(0.015, 0.12, 16)},
      {"shapes/long_lshape", MakeLShape(Eigen::Vector3d(0.04, 0.14, 0.025))},
  };
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) {
    WriteObj(all[i].second, scratch.in("objects/" + all[i].first + ".obj"));
    names.push_back(all[i].first);
  }
  return names;
}

/// `grasp db build` of in/objects into out/NAME with the test's planning options.
Run Build(const Scratch& scratch, const std::string& db, const std::string& extra = "") {
  return RunGrasp(scratch, "db build --meshes " + Quote(scratch.in("objects")) + " --db " +
                               Quote(scratch.out(db)) + " " + kPlan + " " + extra);
}

/// The query documents by object name, without the timing in `stats` (which differs run to
/// run) and the thread count.
std::map<std::string, json> Query(const Scratch& scratch, const std::string& db) {
  const Run run = RunGrasp(scratch, "db query --db " + Quote(scratch.out(db)));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  std::map<std::string, json> out;
  for (json doc : json::parse(run.out)) {
    doc.erase("stats");
    doc["params"].erase("threads");
    out[doc["object"]["name"]] = doc;
  }
  return out;
}

/// The stats JSON of a database.
json Stats(const Scratch& scratch, const std::string& db) {
  const Run run = RunGrasp(scratch, "db stats --format json --db " + Quote(scratch.out(db)));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  return json::parse(run.out);
}

/// Object name -> status in a stats document.
std::map<std::string, std::string> Statuses(const json& stats) {
  std::map<std::string, std::string> out;
  for (const json& o : stats["objects"]) out[o["object"]] = o["status"];
  return out;
}

/// SQLite's own check of the file.
std::string IntegrityCheck(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return "cannot open";
  }
  sqlite3_stmt* stmt = nullptr;
  std::string result = "no answer";
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW) {
    result = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return result;
}

/// Checks a bad input: exit code 2, one "grasp db ...: error: ..." line naming `expected`.
void CheckBadInput(const Run& run, const std::string& expected) {
  grasp::apps::testing::CheckErrorLine(run, "grasp db ", expected);
}

TEST_CASE("grasp db build: query and export give the grasps of grasp plan") {
  Scratch scratch;
  const std::vector<std::string> names = WriteObjects(scratch, 3);
  const Run build = Build(scratch, "grasps.sqlite");
  INFO("stderr: " << build.err);
  REQUIRE(build.code == 0);
  CHECK(build.out.find("3 objects done, 0 failed") != std::string::npos);
  const std::map<std::string, json> docs = Query(scratch, "grasps.sqlite");
  REQUIRE(docs.size() == 3);

  const Run json_export =
      RunGrasp(scratch, "db export --db " + Quote(scratch.out("grasps.sqlite")) + " --out " +
                            Quote(scratch.out("json")));
  REQUIRE(json_export.code == 0);
  const Run csv_export =
      RunGrasp(scratch, "db export --format csv --db " + Quote(scratch.out("grasps.sqlite")) +
                            " --out " + Quote(scratch.out("csv")));
  REQUIRE(csv_export.code == 0);
  for (const std::string& name : names) {
    INFO("object " << name);
    const std::string mesh = scratch.in("objects/" + name + ".obj");
    const Run plan = RunGrasp(scratch, "plan --quiet --mesh " + Quote(mesh) + " " + kPlan +
                                           " --out " + Quote(scratch.out("plan.json")));
    REQUIRE(plan.code == 0);
    const json planned = json::parse(ReadFile(scratch.out("plan.json")));
    REQUIRE(planned["grasps"].size() >= 2);
    REQUIRE(docs.count(name) == 1);
    const json& stored = docs.at(name);
    CHECK(stored["grasps"] == planned["grasps"]);
    CHECK(stored["gripper"] == planned["gripper"]);
    CHECK(stored["object"]["mesh"]["triangles"] == planned["object"]["mesh"]["triangles"]);
    CHECK(stored["params"]["samples"] == 60);
    CHECK(stored["params"]["mesh"] == fs::absolute(mesh).lexically_normal().string());
    // the export writes the same document, and the CSV of grasp plan byte for byte
    const json exported = json::parse(ReadFile(scratch.out("json/" + name + ".json")));
    CHECK(exported["grasps"] == planned["grasps"]);
    CHECK(exported["stats"]["candidates"] == planned["stats"]["candidates"]);
    const Run plan_csv = RunGrasp(scratch, "plan --quiet --mesh " + Quote(mesh) + " " + kPlan +
                                               " --out " + Quote(scratch.out("plan.csv")));
    REQUIRE(plan_csv.code == 0);
    CHECK(ReadFile(scratch.out("csv/" + name + ".csv")) == ReadFile(scratch.out("plan.csv")));
  }

  // --top, --min-score and --object select from the stored grasps
  const Run top = RunGrasp(
      scratch, "db query --db " + Quote(scratch.out("grasps.sqlite")) + " --object box --top 2");
  REQUIRE(top.code == 0);
  const json top_docs = json::parse(top.out);
  REQUIRE(top_docs.size() == 1);
  CHECK(top_docs[0]["grasps"] ==
        json::array({docs.at("box")["grasps"][0], docs.at("box")["grasps"][1]}));
  const double threshold = docs.at("cylinder")["grasps"][1]["score"];
  const Run min_score = RunGrasp(
      scratch, "db query --format csv --db " + Quote(scratch.out("grasps.sqlite")) +
                   " --object cylinder --min-score " + FullPrecision(threshold * 0.999999));
  REQUIRE(min_score.code == 0);
  int rows = 0;
  for (char c : min_score.out) rows += c == '\n';
  // the header and every grasp of the plan scoring at least the threshold (ties included)
  int at_least = 0;
  for (const json& g : docs.at("cylinder")["grasps"]) {
    at_least += g["score"].get<double>() >= threshold * 0.999999;
  }
  CHECK(at_least >= 2);
  CHECK(rows == 1 + at_least);
  CHECK(min_score.out.rfind("object,run,rank,score,", 0) == 0);

  // the stats
  const json stats = Stats(scratch, "grasps.sqlite");
  REQUIRE(stats["runs"].size() == 1);
  CHECK(stats["runs"][0]["objects_done"] == 3);
  for (const json& o : stats["objects"]) {
    const json& grasps = docs.at(o["object"])["grasps"];
    CHECK(o["grasps"] == grasps.size());
    CHECK(o["best_score"] == grasps[0]["score"]);
    // the median of the stored scores, by hand: the middle one, or the mean of the middle two
    std::vector<double> scores;
    for (const json& g : grasps) scores.push_back(g["score"].get<double>());
    REQUIRE(scores.size() >= 2);
    std::sort(scores.begin(), scores.end());
    const std::size_t n = scores.size();
    const double median = n % 2 ? scores[n / 2] : 0.5 * (scores[n / 2 - 1] + scores[n / 2]);
    INFO(o["object"] << ": " << n << " grasps");
    CHECK(o["median_score"].get<double>() == Approx(median).epsilon(1e-12));
  }
}

TEST_CASE("grasp db build: parallel over objects and candidates gives the same database") {
  Scratch scratch;
  WriteObjects(scratch, 4);
  REQUIRE(Build(scratch, "serial.sqlite", "--jobs 1 --threads 1").code == 0);
  REQUIRE(Build(scratch, "parallel.sqlite", "--jobs 2 --threads 4").code == 0);
  CHECK(Query(scratch, "serial.sqlite") == Query(scratch, "parallel.sqlite"));
}

TEST_CASE("grasp db build: a corrupt mesh is recorded as failed and the rest succeeds") {
  Scratch scratch;
  WriteObjects(scratch, 3);
  std::ofstream(scratch.in("objects/corrupt.obj")) << "v 0 0 0\nv 1 0\nf 1 2 7\n";
  std::ofstream(scratch.in("objects/notes.txt")) << "not a mesh extension: ignored\n";
  const Run build = Build(scratch, "grasps.sqlite");
  INFO("stderr: " << build.err);
  CHECK(build.code == 0);
  CHECK(build.out.find("3 objects done, 1 failed") != std::string::npos);
  CHECK(build.err.find("corrupt: failed (") != std::string::npos);
  const json stats = Stats(scratch, "grasps.sqlite");
  const std::map<std::string, std::string> statuses = Statuses(stats);
  CHECK(statuses == std::map<std::string, std::string>{{"box", "done"},
                                                       {"corrupt", "failed"},
                                                       {"cylinder", "done"},
                                                       {"shapes/lshape", "done"}});
  for (const json& o : stats["objects"]) {
    if (o["object"] != "corrupt") continue;
    CHECK(o["reason"].get<std::string>().find("corrupt.obj") != std::string::npos);
    CHECK(o["grasps"] == 0);
  }
  // failed objects are complete: a rerun skips them, --retry-failed plans them again
  const Run again = Build(scratch, "grasps.sqlite");
  CHECK(again.out.find("0 objects done, 0 failed, 4 already complete") != std::string::npos);
  const Run retry = Build(scratch, "grasps.sqlite", "--retry-failed");
  CHECK(retry.out.find("0 objects done, 1 failed, 3 already complete") != std::string::npos);
}

TEST_CASE("grasp db build: interrupted runs resume to the uninterrupted result") {
  Scratch scratch;
  WriteObjects(scratch, 6);
  REQUIRE(Build(scratch, "whole.sqlite", "--jobs 1").code == 0);
  const std::map<std::string, json> whole = Query(scratch, "whole.sqlite");
  REQUIRE(whole.size() == 6);
  std::vector<std::string> args = {"db",        "build", "--meshes",  scratch.in("objects"),
                                   "--db",      "",      "--jobs",    "1",
                                   "--gripper", "panda", "--samples", "60",
                                   "--top",     "5",     "--seed",    "3"};

  for (const int signal : {SIGINT, SIGTERM, SIGKILL}) {
    const std::string db = "interrupted_" + std::to_string(signal) + ".sqlite";
    INFO("signal " << signal);
    args[5] = scratch.out(db);
    const std::string err = scratch.root("stderr_" + std::to_string(signal) + ".txt");
    const pid_t pid = Spawn(args, err);
    REQUIRE(WaitFor(err, "[1/6]"));
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    if (signal == SIGKILL) {
      CHECK(WIFSIGNALED(status));
    } else {
      // the object in flight is finished, then a clean exit with 128 + the signal
      INFO("stderr: " << ReadFile(err));
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 128 + signal);
      CHECK(ReadFile(err).find("interrupted by") != std::string::npos);
    }
    CHECK(IntegrityCheck(scratch.out(db)) == "ok");
    const json partial = Stats(scratch, db);
    CHECK(partial["objects"].size() >= 1);
    CHECK(partial["objects"].size() < 6);
    // the saved objects are complete and equal to the uninterrupted run's
    for (const auto& [name, doc] : Query(scratch, db)) CHECK(doc == whole.at(name));
    const Run resumed = Build(scratch, db, "--jobs 1");
    INFO("resume stderr: " << resumed.err);
    REQUIRE(resumed.code == 0);
    CHECK(resumed.err.find(std::to_string(partial["objects"].size()) + " already complete") !=
          std::string::npos);
    CHECK(Query(scratch, db) == whole);
  }
}

TEST_CASE("grasp db merge: the merged shards equal the unsharded run") {
  Scratch scratch;
  WriteObjects(scratch, 6);
  REQUIRE(Build(scratch, "whole.sqlite").code == 0);
  std::string shards;
  std::set<std::string> seen;
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    const std::string db = "shard" + std::to_string(i) + ".sqlite";
    const Run run = Build(scratch, db, "--shard " + std::to_string(i) + "/3");
    INFO("stderr: " << run.err);
    REQUIRE(run.code == 0);
    CHECK(run.err.find("in shard " + std::to_string(i) + "/3 of 6") != std::string::npos);
    // every object in exactly one shard
    for (const auto& [name, doc] : Query(scratch, db)) CHECK(seen.insert(name).second);
    total += Query(scratch, db).size();
    shards += " " + Quote(scratch.out(db));
  }
  CHECK(total == 6);
  const Run merge = RunGrasp(scratch, "db merge " + Quote(scratch.out("merged.sqlite")) + shards);
  INFO("stderr: " << merge.err);
  REQUIRE(merge.code == 0);
  CHECK(Query(scratch, "merged.sqlite") == Query(scratch, "whole.sqlite"));
  const json stats = Stats(scratch, "merged.sqlite");
  REQUIRE(stats["runs"].size() == 1);
  CHECK(stats["runs"][0]["config_hash"] ==
        Stats(scratch, "whole.sqlite")["runs"][0]["config_hash"]);

  // merging twice the same results keeps one copy; a bad input leaves no output
  const Run twice = RunGrasp(scratch, "db merge " + Quote(scratch.out("twice.sqlite")) + " " +
                                          Quote(scratch.out("merged.sqlite")) + " " +
                                          Quote(scratch.out("whole.sqlite")));
  REQUIRE(twice.code == 0);
  CHECK(Query(scratch, "twice.sqlite") == Query(scratch, "whole.sqlite"));
  std::ofstream(scratch.in("text.sqlite")) << "not a database at all, just some text here\n";
  CheckBadInput(RunGrasp(scratch, "db merge " + Quote(scratch.out("bad.sqlite")) + " " +
                                      Quote(scratch.out("whole.sqlite")) + " " +
                                      Quote(scratch.in("text.sqlite"))),
                "text.sqlite");
  CheckBadInput(RunGrasp(scratch, "db merge " + Quote(scratch.out("merged.sqlite")) + shards),
                "exists");
  CHECK_FALSE(fs::exists(scratch.out("bad.sqlite")));
  for (const std::string& f : scratch.OutFiles()) CHECK(f.find(".tmp-") == std::string::npos);
}

TEST_CASE("the shipped Slurm and Kubernetes jobs build shards that merge into the whole run") {
  Scratch scratch;
  WriteObjects(scratch, 4);
  REQUIRE(Build(scratch, "whole.sqlite").code == 0);
  const std::string repo = GRASP_SOURCE_DIR;
  const std::string common =
      "MESHES=" + Quote(scratch.in("objects")) + " OUT_DIR=" + Quote(scratch.out("shards")) +
      " GRASP=" + Quote(GRASP_BINARY) + " SCRATCH=" + Quote(scratch.root("scratch")) + " ";

  // shard 0 of 2 as Slurm array task 0 runs it
  const std::string slurm = common +
                            "SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_MAX=1 SLURM_CPUS_PER_TASK=2 "
                            "SLURM_SUBMIT_DIR=" +
                            Quote(repo) + " bash " +
                            Quote(repo + "/scripts/cluster/slurm_db_build.sbatch") + " " + kPlan;
  CHECK(std::system((slurm + " 2> " + Quote(scratch.root("slurm.txt"))).c_str()) == 0);

  // shard 1 of 2 as the Kubernetes pod with completion index 1 runs it, with its arguments
  const YAML::Node job = YAML::LoadFile(repo + "/scripts/cluster/k8s_db_build.yaml");
  const YAML::Node container = job["spec"]["template"]["spec"]["containers"][0];
  CHECK(job["spec"]["completionMode"].as<std::string>() == "Indexed");
  std::map<std::string, std::string> env;
  for (const YAML::Node& e : container["env"]) {
    if (e["value"]) env[e["name"].as<std::string>()] = e["value"].as<std::string>();
  }
  CHECK(env["SHARD_COUNT"] == job["spec"]["completions"].as<std::string>());
  REQUIRE(container["command"][1].as<std::string>() == "scripts/cluster/build_shard.sh");
  std::string args;
  for (const YAML::Node& a : container["args"]) args += " " + Quote(a.as<std::string>());
  // the manifest plans *.obj with the panda (as kPlan does); the test adds its small sizes
  CHECK(args.find("'--gripper' 'panda'") != std::string::npos);
  const std::string pod = common + "SHARD_INDEX=1 SHARD_COUNT=2 bash " +
                          Quote(repo + "/" + container["command"][1].as<std::string>()) + args +
                          " --samples 60 --top 5 --seed 3";
  CHECK(std::system((pod + " 2> " + Quote(scratch.root("pod.txt"))).c_str()) == 0);
  INFO("slurm: " << ReadFile(scratch.root("slurm.txt"))
                 << "\npod: " << ReadFile(scratch.root("pod.txt")));
  REQUIRE(fs::exists(scratch.out("shards/shard-0-of-2.sqlite")));
  REQUIRE(fs::exists(scratch.out("shards/shard-1-of-2.sqlite")));
  const Run merge = RunGrasp(scratch, "db merge " + Quote(scratch.out("merged.sqlite")) + " " +
                                          Quote(scratch.out("shards/shard-0-of-2.sqlite")) + " " +
                                          Quote(scratch.out("shards/shard-1-of-2.sqlite")));
  REQUIRE(merge.code == 0);
  CHECK(Query(scratch, "merged.sqlite") == Query(scratch, "whole.sqlite"));
  // the working copies are gone
  CHECK(fs::is_empty(scratch.root("scratch")));
}

TEST_CASE("grasp db: bad input is one line, exit code 2 and no database") {
  Scratch scratch;
  WriteObjects(scratch, 1);
  const std::string objects = Quote(scratch.in("objects"));
  const std::string db = Quote(scratch.out("new.sqlite"));
  CheckBadInput(RunGrasp(scratch, "db build --meshes /nonexistent --db " + db), "/nonexistent");
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " + db + " --shard 3/3"),
                "--shard '3/3'");
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " + db + " --shard x"),
                "--shard 'x'");
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " + db + " --jobs 0"),
                "--jobs");
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " + db + " --ext stl"),
                "no mesh file found");
  CheckBadInput(
      RunGrasp(scratch, "db build --meshes " + objects + " --db /nonexistent/dir/x.sqlite"),
      "/nonexistent/dir");
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " + db + " --samples 0"),
                "--samples");
  std::ofstream(scratch.in("bad.yaml")) << "samples: 10\nunknown_key: 3\n";
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " + db + " --config " +
                                      Quote(scratch.in("bad.yaml"))),
                "unknown_key");
  CHECK(scratch.OutFiles().empty());
  std::ofstream(scratch.in("text.sqlite")) << "not a database at all, just some text here\n";
  CheckBadInput(RunGrasp(scratch, "db build --meshes " + objects + " --db " +
                                      Quote(scratch.in("text.sqlite"))),
                "not a database");
  CheckBadInput(RunGrasp(scratch, "db query --db " + db), "no such file");
  CheckBadInput(RunGrasp(scratch, "db stats --db " + Quote(scratch.in("text.sqlite"))),
                "not a database");
  CHECK(scratch.OutFiles().empty());

  // a real database with wrong selections
  REQUIRE(Build(scratch, "grasps.sqlite").code == 0);
  const std::string grasps = Quote(scratch.out("grasps.sqlite"));
  CheckBadInput(RunGrasp(scratch, "db query --db " + grasps + " --object nothing"), "nothing");
  CheckBadInput(RunGrasp(scratch, "db query --db " + grasps + " --run 7"), "--run 7");
  CheckBadInput(RunGrasp(scratch, "db query --db " + grasps + " --format xml"), "--format 'xml'");
  CheckBadInput(RunGrasp(scratch, "db export --db " + grasps + " --out " + Quote(scratch.in(""))),
                "holds files (choose an empty or new one)");
  CheckBadInput(RunGrasp(scratch, "db export --db " + grasps + " --out /nonexistent/dir/x"),
                "/nonexistent/dir");
  // a second config makes a second run: export needs --run
  REQUIRE(RunGrasp(scratch, "db build --meshes " + objects + " --db " + grasps +
                                " --gripper panda --samples 40 --top 3")
              .code == 0);
  CheckBadInput(
      RunGrasp(scratch, "db export --db " + grasps + " --out " + Quote(scratch.out("export"))),
      "--run");
  CHECK(RunGrasp(scratch,
                 "db export --run 2 --db " + grasps + " --out " + Quote(scratch.out("export")))
            .code == 0);
  CHECK(fs::exists(scratch.out("export/box.json")));
}

TEST_CASE("grasp db build: three procedural and two YCB objects") {
  GRASP_REQUIRE_SHARED(banana, "meshes/ycb/011_banana/textured.obj");
  GRASP_REQUIRE_SHARED(can, "meshes/ycb/005_tomato_soup_can/textured.obj");
  Scratch scratch;
  WriteObjects(scratch, 3);
  // a list file: relative paths to the procedural objects, absolute ones to YCB
  std::ofstream(scratch.in("list.txt")) << "# five objects\nobjects/box.obj\nobjects/cylinder.obj\n"
                                        << "objects/shapes/lshape.obj\n\n"
                                        << banana << "\n"
                                        << can << "\n";
  const Run build = RunGrasp(scratch, "db build --meshes " + Quote(scratch.in("list.txt")) +
                                          " --db " + Quote(scratch.out("five.sqlite")) +
                                          " --gripper panda --samples 150 --top 5");
  INFO("stderr: " << build.err);
  REQUIRE(build.code == 0);
  CHECK(build.out.find("5 objects done, 0 failed") != std::string::npos);
  const json stats = Stats(scratch, "five.sqlite");
  REQUIRE(stats["objects"].size() == 5);
  for (const json& o : stats["objects"]) {
    INFO(o.dump());
    CHECK(o["status"] == "done");
    CHECK(o["grasps"].get<int>() >= 1);
    CHECK(o["best_score"].get<double>() > 0.0);
  }
}

}  // namespace

TEST_CASE("grasp db: failed objects are shown when asked for") {
  Scratch scratch;
  WriteObjects(scratch, 2);
  std::ofstream(scratch.in("objects/corrupt.obj")) << "v 0 0 0\nv 1 0\nf 1 2 7\n";
  REQUIRE(Build(scratch, "g.sqlite").code == 0);
  const std::string db = " --db " + Quote(scratch.out("g.sqlite"));
  // by name: the failure, not an empty list
  const Run named = RunGrasp(scratch, "db query --object corrupt" + db);
  REQUIRE(named.code == 0);
  const json failure = json::parse(named.out);
  REQUIRE(failure.size() == 1);
  CHECK(failure[0]["status"] == "failed");
  CHECK(failure[0]["object"]["name"] == "corrupt");
  CHECK(failure[0]["reason"].get<std::string>().find("corrupt.obj") != std::string::npos);
  // by status
  CHECK(json::parse(RunGrasp(scratch, "db query" + db).out).size() == 2);
  CHECK(json::parse(RunGrasp(scratch, "db query --status failed" + db).out).size() == 1);
  CHECK(json::parse(RunGrasp(scratch, "db query --status all" + db).out).size() == 3);
  const Run csv = RunGrasp(scratch, "db query --status all --format csv" + db);
  CHECK(csv.out.find(",outcome,reason\n") != std::string::npos);
  CHECK(csv.out.find(",failed,") != std::string::npos);
  CheckBadInput(RunGrasp(scratch, "db query --status some" + db), "--status 'some'");
  // the report's index lists it with its reason
  const Run report = RunGrasp(scratch, "report --quiet --out " + Quote(scratch.out("r")) + db);
  REQUIRE(report.code == 0);
  const std::string index = ReadFile(scratch.out("r/index.html"));
  CHECK(index.find("<tr class=\"failed\"><td>corrupt</td>") != std::string::npos);
}

TEST_CASE("grasp db export: objects whose names clash as files all get a file") {
  Scratch scratch;
  fs::create_directories(scratch.in("objects"));
  const grasp::geometry::TriangleMesh can = grasp::geometry::MakeCylinder(0.03, 0.1, 24);
  for (const char* name : {"x y", "x_y", "x?y"}) {
    std::ofstream obj(scratch.in(std::string("objects/") + name + ".obj"));
    for (int v = 0; v < can.num_vertices(); ++v) {
      obj << "v " << can.vertices(v, 0) << " " << can.vertices(v, 1) << " " << can.vertices(v, 2)
          << "\n";
    }
    for (int f = 0; f < can.num_triangles(); ++f) {
      obj << "f " << can.triangles(f, 0) + 1 << " " << can.triangles(f, 1) + 1 << " "
          << can.triangles(f, 2) + 1 << "\n";
    }
  }
  REQUIRE(Build(scratch, "g.sqlite").code == 0);
  const Run out = RunGrasp(scratch, "db export --db " + Quote(scratch.out("g.sqlite")) + " --out " +
                                        Quote(scratch.out("export")));
  REQUIRE(out.code == 0);
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(scratch.out("export"))) {
    files.insert(entry.path().filename().string());
  }
  CHECK(files == std::set<std::string>{"x_y.json", "x_y_2.json", "x_y_3.json"});
}

TEST_CASE("grasp db: damaged and foreign databases are bad input (exit code 2)") {
  Scratch scratch;
  WriteObjects(scratch, 1);
  REQUIRE(Build(scratch, "g.sqlite").code == 0);
  // the grasps table dropped
  const std::string dropped = scratch.out("dropped.sqlite");
  fs::copy_file(scratch.out("g.sqlite"), dropped);
  {
    sqlite3* db = nullptr;
    REQUIRE(sqlite3_open(dropped.c_str(), &db) == SQLITE_OK);
    REQUIRE(sqlite3_exec(db, "DROP TABLE grasps", nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(db);
  }
  for (const char* command : {"db query", "db stats", "db export --out x"}) {
    INFO(command);
    const Run run = RunGrasp(scratch, std::string(command) + " --db " + Quote(dropped));
    CheckBadInput(run, "grasps");
  }
  // pages overwritten with garbage after the header
  const std::string damaged = scratch.out("damaged.sqlite");
  {
    std::string bytes = ReadFile(scratch.out("g.sqlite"));
    REQUIRE(bytes.size() > 8192);
    for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 37);
    std::ofstream(damaged, std::ios::binary) << bytes;
  }
  const Run query = RunGrasp(scratch, "db query --db " + Quote(damaged));
  CHECK(query.code == 2);
  CHECK(query.ErrLines().size() == 1);
}

TEST_CASE("grasp db: a database in a directory this process cannot write is readable") {
  Scratch scratch;
  WriteObjects(scratch, 1);
  REQUIRE(Build(scratch, "g.sqlite").code == 0);
  const json expected = Stats(scratch, "g.sqlite");
  fs::create_directories(scratch.root("ro"));
  fs::copy_file(scratch.out("g.sqlite"), scratch.root("ro/g.sqlite"));
  fs::permissions(scratch.root("ro"), fs::perms::owner_read | fs::perms::owner_exec |
                                          fs::perms::group_read | fs::perms::group_exec |
                                          fs::perms::others_read | fs::perms::others_exec);
  std::string command = "db stats --format json --db " + Quote(scratch.root("ro/g.sqlite"));
  if (geteuid() == 0) {
    // root writes everywhere: read as nobody
    if (std::system("command -v setpriv > /dev/null") != 0) {
      GRASP_SKIP("setpriv is missing");
    }
    fs::permissions(scratch.root(""), fs::perms::others_exec | fs::perms::others_read,
                    fs::perm_options::add);
    const std::string out = scratch.root("ro_stdout.txt"), err = scratch.root("ro_stderr.txt");
    std::ofstream(out).close();
    std::ofstream(err).close();
    const int status =
        std::system(("setpriv --reuid=65534 --regid=65534 --clear-groups " + Quote(GRASP_BINARY) +
                     " " + command + " > " + Quote(out) + " 2> " + Quote(err))
                        .c_str());
    INFO("stderr: " << ReadFile(err));
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    CHECK(json::parse(ReadFile(out))["objects"] == expected["objects"]);
  } else {
    const Run run = RunGrasp(scratch, command);
    INFO("stderr: " << run.err);
    REQUIRE(run.code == 0);
    CHECK(json::parse(run.out)["objects"] == expected["objects"]);
  }
  CHECK_FALSE(fs::exists(scratch.root("ro/g.sqlite-shm")));
}

TEST_CASE("grasp db build: two builds on one new database share the work") {
  Scratch scratch;
  WriteObjects(scratch, 6);
  std::vector<std::string> args = {"db",        "build",
                                   "--meshes",  scratch.in("objects"),
                                   "--db",      scratch.out("shared.sqlite"),
                                   "--jobs",    "1",
                                   "--gripper", "panda",
                                   "--samples", "60",
                                   "--top",     "5",
                                   "--seed",    "3"};
  const std::string err_a = scratch.root("a.txt"), err_b = scratch.root("b.txt");
  const pid_t a = Spawn(args, err_a);
  const pid_t b = Spawn(args, err_b);
  int status_a = 0, status_b = 0;
  waitpid(a, &status_a, 0);
  waitpid(b, &status_b, 0);
  INFO("a: " << ReadFile(err_a) << "\nb: " << ReadFile(err_b));
  REQUIRE(WIFEXITED(status_a));
  REQUIRE(WIFEXITED(status_b));
  CHECK(WEXITSTATUS(status_a) == 0);
  CHECK(WEXITSTATUS(status_b) == 0);
  // every object once, with the grasps of a single build
  const json stats = Stats(scratch, "shared.sqlite");
  CHECK(stats["objects"].size() == 6);
  REQUIRE(Build(scratch, "alone.sqlite", "--jobs 1").code == 0);
  CHECK(Query(scratch, "shared.sqlite") == Query(scratch, "alone.sqlite"));
  // each object planned by exactly one of them: the progress lines name each object once
  int planned = 0;
  for (const std::string& err : {ReadFile(err_a), ReadFile(err_b)}) {
    for (std::size_t at = err.find("grasp db build: ["); at != std::string::npos;
         at = err.find("grasp db build: [", at + 1)) {
      ++planned;
    }
  }
  CHECK(planned == 6);
}

TEST_CASE("grasp db build: an interrupt drops a long object in flight instead of finishing it") {
  Scratch scratch;
  WriteObjects(scratch, 1);
  // a plan that would take minutes
  const std::vector<std::string> args = {"db",        "build",
                                         "--meshes",  scratch.in("objects"),
                                         "--db",      scratch.out("long.sqlite"),
                                         "--gripper", "panda",
                                         "--samples", "400000",
                                         "--threads", "1"};
  const std::string err = scratch.root("err.txt");
  const pid_t pid = Spawn(args, err);
  REQUIRE(WaitFor(err, "to plan"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  INFO("stderr: " << ReadFile(err));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  // nothing saved for it; the claim is gone, so the next build plans it
  const json stats = Stats(scratch, "long.sqlite");
  CHECK(stats["objects"].empty());
  const Run resumed = Build(scratch, "long.sqlite");
  CHECK(resumed.code == 0);
  CHECK(Stats(scratch, "long.sqlite")["objects"].size() == 1);
}

TEST_CASE("grasp db build --no-resume plans finished objects again (issue 25 item 8)") {
  Scratch scratch;
  WriteObjects(scratch, 2);
  REQUIRE(Build(scratch, "again.sqlite", "--jobs 1").code == 0);
  const std::map<std::string, json> first = Query(scratch, "again.sqlite");
  REQUIRE(first.size() == 2);
  const Run again = Build(scratch, "again.sqlite", "--jobs 1 --no-resume");
  INFO("stdout: " << again.out << "\nstderr: " << again.err);
  REQUIRE(again.code == 0);
  // both objects planned by this build, none skipped or left to another build
  CHECK(again.err.find("0 already complete, 2 to plan") != std::string::npos);
  CHECK(again.err.find("[2/2]") != std::string::npos);
  CHECK(again.out.find("2 objects done, 0 failed, 0 already complete;") != std::string::npos);
  CHECK(again.out.find("planned by another build") == std::string::npos);
  // the same seed: the replaced results equal the first ones
  CHECK(Query(scratch, "again.sqlite") == first);
  CHECK(Stats(scratch, "again.sqlite")["objects"].size() == 2);
}

TEST_CASE("grasp db build --masses: each object planned with its weight, as grasp plan --mass") {
  Scratch scratch;
  const std::vector<std::string> names = WriteObjects(scratch, 2);  // box, cylinder
  const std::string masses = scratch.Write("m.csv", "name,kg\nbox,0.4\ncylinder,0.15\n");
  const Run build = Build(scratch, "w.sqlite", "--masses " + Quote(masses));
  INFO("stderr: " << build.err);
  REQUIRE(build.code == 0);
  const std::map<std::string, json> docs = Query(scratch, "w.sqlite");
  REQUIRE(docs.size() == 2);
  for (const auto& [name, kg] : {std::pair<std::string, double>{"box", 0.4}, {"cylinder", 0.15}}) {
    INFO("object " << name);
    const Run plan = RunGrasp(scratch, "plan --quiet --mesh " +
                                           Quote(scratch.in("objects/" + name + ".obj")) + " " +
                                           kPlan + " --mass " + FullPrecision(kg) + " --out " +
                                           Quote(scratch.out("plan.json")));
    REQUIRE(plan.code == 0);
    const json planned = json::parse(ReadFile(scratch.out("plan.json")));
    CHECK(docs.at(name)["params"]["mass"] == kg);
    CHECK(docs.at(name)["grasps"] == planned["grasps"]);
  }
  // other masses are another run: planned again, not skipped
  const std::string heavier = scratch.Write("m2.csv", "box,0.8\ncylinder,0.15\n");
  const Run again = Build(scratch, "w.sqlite", "--masses " + Quote(heavier));
  REQUIRE(again.code == 0);
  CHECK(again.out.find("2 objects done, 0 failed, 0 already complete;") != std::string::npos);
  // an object the file does not list: one line, exit code 2, no database
  const std::string partial = scratch.Write("m3.csv", "box,0.4\n");
  CheckBadInput(Build(scratch, "none.sqlite", "--masses " + Quote(partial)),
                "grasp db build: error: --masses '" + partial +
                    "' lists no mass for 'cylinder'");
  CHECK_FALSE(fs::exists(scratch.out("none.sqlite")));
}
