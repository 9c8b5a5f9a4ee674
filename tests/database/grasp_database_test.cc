#include "database/grasp_database.h"

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>
#include <vector>

#include "database/database_test_common.h"

namespace grasp::database {
namespace {

namespace fs = std::filesystem;

using testing::TempDb;

GraspRecord MakeGrasp(int rank, double score) {
  GraspRecord g;
  g.rank = rank;
  g.score = score;
  g.p_OG = Eigen::Vector3d(0.1 * rank, -0.2, 0.3);
  g.q_OG_wxyz = Eigen::Vector4d(0.5, 0.5, -0.5, 0.5);
  g.approach = Eigen::Vector3d(0, 0, -1);
  g.width = 0.04;
  g.draw = 17 + rank;
  g.num_contacts = 2;
  g.contacts_json = "[{\"position\":[0,0,0]}]";
  g.scores.status = "ok";
  g.scores.force_closure = true;
  g.scores.closed = rank % 2 == 0;
  g.scores.num_hyperplanes = 40 + rank;
  g.scores.epsilon = 0.01;
  g.scores.gws_volume = 1e-6;
  g.scores.min_radius = score * 1.01;
  g.scores.min_radius_exact = score;
  g.scores.volume = std::numeric_limits<double>::infinity();  // an open surface
  g.grasp_json = "{\"rank\":" + std::to_string(rank) + "}";
  return g;
}

ObjectWrite MakeObject(const std::string& name, int grasps) {
  ObjectWrite w;
  w.object.name = name;
  w.object.path = "/meshes/" + name + ".obj";
  w.object.content_hash = std::string(64, name[0]);
  w.object.num_vertices = 8;
  w.object.num_faces = 12;
  w.object.volume = 0.001;
  w.object.bbox_min = Eigen::Vector3d(-0.05, -0.05, 0);
  w.object.bbox_max = Eigen::Vector3d(0.05, 0.05, 0.1);
  w.result.seconds = 1.5;
  w.result.plan_json = "{\"object\":{\"name\":\"" + name + "\"}}";
  for (int i = 0; i < grasps; ++i) w.result.grasps.push_back(MakeGrasp(i, 0.05 - 0.01 * i));
  return w;
}

RunRecord MakeRun(const std::string& hash) {
  RunRecord r;
  r.config_hash = hash;
  r.config_json = "{\"samples\":10}";
  r.version = "0.1.0";
  r.seed = 42;
  return r;
}

GripperRecord MakeGripper() { return {"panda", "parallel_jaw", "name: panda\n"}; }

void CheckEqual(const GraspRecord& a, const GraspRecord& b) {
  CHECK(a.rank == b.rank);
  CHECK(a.score == b.score);
  CHECK(a.p_OG == b.p_OG);
  CHECK(a.q_OG_wxyz == b.q_OG_wxyz);
  CHECK(a.approach == b.approach);
  CHECK(a.width == b.width);
  CHECK(a.draw == b.draw);
  CHECK(a.num_contacts == b.num_contacts);
  CHECK(a.contacts_json == b.contacts_json);
  CHECK(a.scores.status == b.scores.status);
  CHECK(a.scores.force_closure == b.scores.force_closure);
  CHECK(a.scores.offset_resistible == b.scores.offset_resistible);
  CHECK(a.scores.closed == b.scores.closed);
  CHECK(a.scores.num_hyperplanes == b.scores.num_hyperplanes);
  CHECK(a.scores.epsilon == b.scores.epsilon);
  CHECK(a.scores.gws_volume == b.scores.gws_volume);
  CHECK(a.scores.min_radius == b.scores.min_radius);
  CHECK(a.scores.min_radius_exact == b.scores.min_radius_exact);
  CHECK(a.scores.volume == b.scores.volume);
  CHECK(a.grasp_json == b.grasp_json);
}

TEST_CASE("a written object reads back field for field") {
  TempDb temp;
  const ObjectWrite written = MakeObject("mug", 3);
  std::int64_t run = 0;
  {
    GraspDatabase db(temp.path(), OpenMode::kCreate);
    run = db.EnsureRun(MakeRun("aaaa"), db.EnsureGripper(MakeGripper()));
    db.WriteObject(run, written);
  }
  GraspDatabase db(temp.path(), OpenMode::kReadOnly);
  const std::vector<StoredResult> results = db.ReadResults({});
  REQUIRE(results.size() == 1);
  const StoredResult& r = results[0];
  CHECK(r.run_id == run);
  CHECK(r.run.config_hash == "aaaa");
  CHECK(r.run.config_json == "{\"samples\":10}");
  CHECK(r.run.seed == 42u);
  CHECK(r.gripper.name == "panda");
  CHECK(r.gripper.yaml == "name: panda\n");
  CHECK(r.object.name == "mug");
  CHECK(r.object.path == written.object.path);
  CHECK(r.object.content_hash == written.object.content_hash);
  CHECK(r.object.num_vertices == 8);
  CHECK(r.object.num_faces == 12);
  CHECK(r.object.volume == 0.001);
  REQUIRE(r.object.bbox_min);
  CHECK(*r.object.bbox_max == *written.object.bbox_max);
  CHECK(r.result.status == ResultStatus::kDone);
  CHECK(r.result.seconds == 1.5);
  CHECK(r.result.plan_json == written.result.plan_json);
  CHECK(!r.finished.empty());
  REQUIRE(r.result.grasps.size() == 3);
  for (int i = 0; i < 3; ++i) CheckEqual(r.result.grasps[i], written.result.grasps[i]);
  CHECK(std::isinf(r.result.grasps[0].scores.volume));
}

TEST_CASE("runs and grippers are identified by their hashes") {
  TempDb temp;
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  const std::int64_t gripper = db.EnsureGripper(MakeGripper());
  CHECK(db.EnsureGripper(MakeGripper()) == gripper);
  CHECK(db.EnsureGripper({"hand3", "multi_finger", "name: hand3\n"}) != gripper);
  const std::int64_t a = db.EnsureRun(MakeRun("aaaa"), gripper);
  CHECK(db.EnsureRun(MakeRun("aaaa"), gripper) == a);
  const std::int64_t b = db.EnsureRun(MakeRun("bbbb"), gripper);
  CHECK(b != a);
  db.WriteObject(a, MakeObject("box", 2));
  const std::vector<StoredRun> runs = db.ReadRuns();
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].objects_done == 1);
  CHECK(runs[0].grasps == 2);
  CHECK(runs[1].objects_done == 0);
}

TEST_CASE("a result is found by run, name and content, and rewriting replaces it") {
  TempDb temp;
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  const std::int64_t gripper = db.EnsureGripper(MakeGripper());
  const std::int64_t run = db.EnsureRun(MakeRun("aaaa"), gripper);
  const std::int64_t other = db.EnsureRun(MakeRun("bbbb"), gripper);
  ObjectWrite box = MakeObject("box", 4);
  CHECK_FALSE(db.FindResult(run, "box", box.object.content_hash));
  db.WriteObject(run, box);
  CHECK(db.FindResult(run, "box", box.object.content_hash) == ResultStatus::kDone);
  CHECK_FALSE(db.FindResult(other, "box", box.object.content_hash));
  CHECK_FALSE(db.FindResult(run, "box", std::string(64, 'z')));  // the mesh changed

  // a failure replaces the four grasps
  box.result.status = ResultStatus::kFailed;
  box.result.reason = "no grasp";
  box.result.grasps.clear();
  db.WriteObject(run, box);
  CHECK(db.FindResult(run, "box", box.object.content_hash) == ResultStatus::kFailed);
  const std::vector<StoredResult> results = db.ReadResults({});
  REQUIRE(results.size() == 1);
  CHECK(results[0].result.reason == "no grasp");
  CHECK(results[0].result.grasps.empty());
  ResultFilter done;
  done.include_failed = false;
  CHECK(db.ReadResults(done).empty());
}

TEST_CASE("a changed mesh replaces the result of its earlier version in the run") {
  TempDb temp;
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  const std::int64_t gripper = db.EnsureGripper(MakeGripper());
  const std::int64_t run = db.EnsureRun(MakeRun("aaaa"), gripper);
  const std::int64_t other = db.EnsureRun(MakeRun("bbbb"), gripper);
  ObjectWrite before = MakeObject("mug", 3);
  db.WriteObject(run, before);
  db.WriteObject(other, before);
  ObjectWrite after = MakeObject("mug", 2);
  after.object.content_hash = std::string(64, 'f');
  db.WriteObject(run, after);
  CHECK_FALSE(db.FindResult(run, "mug", before.object.content_hash));
  CHECK(db.FindResult(run, "mug", after.object.content_hash) == ResultStatus::kDone);
  // the other run keeps its result of the earlier version
  CHECK(db.FindResult(other, "mug", before.object.content_hash) == ResultStatus::kDone);
  ResultFilter filter;
  filter.run = run;
  const std::vector<StoredResult> results = db.ReadResults(filter);
  REQUIRE(results.size() == 1);
  CHECK(results[0].object.content_hash == after.object.content_hash);
  CHECK(results[0].result.grasps.size() == 2);
}

TEST_CASE("the filter selects objects, runs, the top grasps and a minimum score") {
  TempDb temp;
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  const std::int64_t gripper = db.EnsureGripper(MakeGripper());
  const std::int64_t a = db.EnsureRun(MakeRun("aaaa"), gripper);
  const std::int64_t b = db.EnsureRun(MakeRun("bbbb"), gripper);
  db.WriteObject(a, MakeObject("mug", 5));  // scores 0.05, 0.04, ..., 0.01
  db.WriteObject(a, MakeObject("box", 2));
  db.WriteObject(b, MakeObject("box", 1));
  CHECK(db.ReadResults({}).size() == 3);
  ResultFilter filter;
  filter.object = "box";
  const std::vector<StoredResult> boxes = db.ReadResults(filter);
  REQUIRE(boxes.size() == 2);
  CHECK(boxes[0].run_id == a);  // by name, then run
  CHECK(boxes[1].run_id == b);
  filter.run = b;
  CHECK(db.ReadResults(filter).size() == 1);
  ResultFilter top;
  top.object = "mug";
  top.top = 2;
  const std::vector<StoredResult> mug = db.ReadResults(top);
  REQUIRE(mug.size() == 1);
  REQUIRE(mug[0].result.grasps.size() == 2);
  CHECK(mug[0].result.grasps[0].rank == 0);
  CHECK(mug[0].result.grasps[1].rank == 1);
  ResultFilter min_score;
  min_score.object = "mug";
  min_score.min_score = 0.025;
  CHECK(db.ReadResults(min_score)[0].result.grasps.size() == 3);
}

TEST_CASE("files that are not grasp databases are refused with their name") {
  TempDb temp;
  SECTION("missing") {
    CHECK_THROWS_WITH(GraspDatabase(temp.path(), OpenMode::kReadOnly),
                      Catch::Contains(temp.path()) && Catch::Contains("no such file"));
  }
  SECTION("a text file") {
    std::ofstream(temp.path()) << "this is not a database, it is a text file of some length\n";
    CHECK_THROWS_WITH(GraspDatabase(temp.path(), OpenMode::kReadOnly),
                      Catch::Contains(temp.path()) && Catch::Contains("not a database"));
    CHECK_THROWS_AS(GraspDatabase(temp.path(), OpenMode::kCreate), DatabaseError);
  }
  SECTION("another SQLite database is left unchanged") {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(temp.path().c_str(), &raw) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw, "CREATE TABLE t(x)", nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
    CHECK_THROWS_WITH(GraspDatabase(temp.path(), OpenMode::kCreate),
                      Catch::Contains("is not a grasp database"));
    REQUIRE(sqlite3_open(temp.path().c_str(), &raw) == SQLITE_OK);
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &stmt, nullptr);
    REQUIRE(sqlite3_step(stmt) == SQLITE_ROW);
    CHECK(std::string(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0))) == "delete");
    sqlite3_finalize(stmt);
    sqlite3_close(raw);
  }
  SECTION("another schema version") {
    { GraspDatabase db(temp.path(), OpenMode::kCreate); }
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(temp.path().c_str(), &raw) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw, "UPDATE meta SET value = '99' WHERE key = 'schema_version'", nullptr,
                         nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
    CHECK_THROWS_WITH(GraspDatabase(temp.path(), OpenMode::kReadOnly),
                      Catch::Contains("schema version 99"));
  }
  SECTION("a FIFO and a device (the FIFO's read blocked forever)") {
    REQUIRE(mkfifo(temp.path().c_str(), 0600) == 0);
    for (const std::string& special : {temp.path(), std::string("/dev/zero")}) {
      for (const OpenMode mode : {OpenMode::kReadOnly, OpenMode::kCreate}) {
        CHECK_THROWS_WITH(GraspDatabase(special, mode),
                          Catch::Contains("database '" + special + "': is not a regular file"));
      }
    }
    fs::remove(temp.path());
  }
  SECTION("a directory") {
    fs::create_directories(temp.path());
    CHECK_THROWS_WITH(GraspDatabase(temp.path(), OpenMode::kCreate),
                      Catch::Contains("is a directory"));
    fs::remove(temp.path());
  }
}

ValidationRecord MakeValidation(int rank) {
  ValidationRecord v;
  v.status = "ok";
  v.hold_success = rank % 2 == 0;
  if (rank != 1) v.breaking_force = 10.0 + rank;  // rank 1 never slipped
  v.predicted_force = 12.5;
  if (v.breaking_force) v.force_ratio = *v.breaking_force / v.predicted_force;
  v.max_penetration = 2e-4;
  v.validation_json = "{\"rank\":" + std::to_string(rank) + "}";
  v.setup_json = "{\"mass\":0.5}";
  return v;
}

void CheckEqual(const ValidationRecord& a, const ValidationRecord& b) {
  CHECK(a.status == b.status);
  CHECK(a.hold_success == b.hold_success);
  CHECK(a.breaking_force == b.breaking_force);
  CHECK(a.predicted_force == b.predicted_force);
  CHECK(a.force_ratio == b.force_ratio);
  CHECK(a.max_penetration == b.max_penetration);
  CHECK(a.validation_json == b.validation_json);
  CHECK(a.setup_json == b.setup_json);
}

TEST_CASE("validations read back with their grasps and go with them") {
  TempDb temp;
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  const std::int64_t run = db.EnsureRun(MakeRun("aaaa"), db.EnsureGripper(MakeGripper()));
  const ObjectWrite mug = MakeObject("mug", 3);
  db.WriteObject(run, mug);
  db.WriteValidations(run, "mug", mug.object.content_hash,
                      {{0, MakeValidation(0)}, {1, MakeValidation(1)}});
  std::vector<StoredResult> results = db.ReadResults({});
  REQUIRE(results.size() == 1);
  REQUIRE(results[0].result.grasps.size() == 3);
  REQUIRE(results[0].result.grasps[0].validation);
  REQUIRE(results[0].result.grasps[1].validation);
  CHECK_FALSE(results[0].result.grasps[2].validation);
  CheckEqual(*results[0].result.grasps[0].validation, MakeValidation(0));
  CheckEqual(*results[0].result.grasps[1].validation, MakeValidation(1));
  CHECK_FALSE(results[0].result.grasps[1].validation->breaking_force);
  CHECK(results[0].result.grasps[0].validation->validated.size() == 20);  // 2026-12-22T13:40:00Z

  // validating again replaces
  ValidationRecord again = MakeValidation(0);
  again.hold_success = false;
  db.WriteValidations(run, "mug", mug.object.content_hash, {{0, again}});
  results = db.ReadResults({});
  CHECK_FALSE(results[0].result.grasps[0].validation->hold_success);

  // a bad rank or another mesh writes nothing
  CHECK_THROWS_AS(db.WriteValidations(run, "mug", mug.object.content_hash,
                                      {{2, MakeValidation(2)}, {7, MakeValidation(7)}}),
                  DatabaseError);
  CHECK_THROWS_AS(
      db.WriteValidations(run, "mug", std::string(64, 'z'), {{0, MakeValidation(0)}}),
      DatabaseError);
  CHECK_FALSE(db.ReadResults({})[0].result.grasps[2].validation);

  // a new result of the object drops them with its grasps
  db.WriteObject(run, mug);
  const std::vector<StoredResult> replanned = db.ReadResults({});
  REQUIRE(replanned.size() == 1);
  for (const GraspRecord& g : replanned[0].result.grasps) CHECK_FALSE(g.validation);
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(temp.path().c_str(), &raw) == SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(raw, "SELECT count(*) FROM validations", -1, &stmt, nullptr);
  REQUIRE(sqlite3_step(stmt) == SQLITE_ROW);
  CHECK(sqlite3_column_int(stmt, 0) == 0);
  sqlite3_finalize(stmt);
  sqlite3_close(raw);
}

TEST_CASE("a written grasp's validation is stored with it (merges carry them)") {
  TempDb temp;
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  const std::int64_t run = db.EnsureRun(MakeRun("aaaa"), db.EnsureGripper(MakeGripper()));
  ObjectWrite box = MakeObject("box", 2);
  box.result.grasps[1].validation = MakeValidation(1);
  db.WriteObject(run, box);
  const std::vector<StoredResult> results = db.ReadResults({});
  REQUIRE(results[0].result.grasps.size() == 2);
  CHECK_FALSE(results[0].result.grasps[0].validation);
  REQUIRE(results[0].result.grasps[1].validation);
  CheckEqual(*results[0].result.grasps[1].validation, MakeValidation(1));
}

TEST_CASE("a file made before the validations table reads, and gets it when written") {
  TempDb temp;
  {
    GraspDatabase db(temp.path(), OpenMode::kCreate);
    db.WriteObject(db.EnsureRun(MakeRun("aaaa"), db.EnsureGripper(MakeGripper())),
                   MakeObject("box", 2));
  }
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(temp.path().c_str(), &raw) == SQLITE_OK);
  REQUIRE(sqlite3_exec(raw, "DROP TABLE validations", nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(raw);
  {
    GraspDatabase db(temp.path(), OpenMode::kReadOnly);
    const std::vector<StoredResult> results = db.ReadResults({});
    REQUIRE(results.size() == 1);
    CHECK(results[0].result.grasps.size() == 2);
    CHECK_FALSE(results[0].result.grasps[0].validation);
  }
  GraspDatabase db(temp.path(), OpenMode::kCreate);
  db.WriteValidations(1, "box", MakeObject("box", 2).object.content_hash,
                      {{0, MakeValidation(0)}});
  CHECK(db.ReadResults({})[0].result.grasps[0].validation);
}

TEST_CASE("connections opening one new database at once all get it") {
  // switching a new file to WAL needs it to itself: a concurrent reader is no error
  for (int round = 0; round < 10; ++round) {
    TempDb temp;
    constexpr int kConnections = 6;
    std::vector<std::string> errors(kConnections);
    std::atomic<int> ready{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < kConnections; ++i) {
      threads.emplace_back([&, i] {
        ++ready;
        while (ready < kConnections) {
        }
        try {
          GraspDatabase db(temp.path(), OpenMode::kCreate);
          db.EnsureGripper(MakeGripper());
        } catch (const DatabaseError& e) {
          errors[i] = e.what();
        }
      });
    }
    for (std::thread& t : threads) t.join();
    for (const std::string& error : errors) CHECK(error.empty());
  }
}

TEST_CASE("a new database is in WAL mode with the documented tables") {
  TempDb temp;
  { GraspDatabase db(temp.path(), OpenMode::kCreate); }
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(temp.path().c_str(), &raw) == SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &stmt, nullptr);
  REQUIRE(sqlite3_step(stmt) == SQLITE_ROW);
  CHECK(std::string(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0))) == "wal");
  sqlite3_finalize(stmt);
  sqlite3_prepare_v2(raw, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", -1,
                     &stmt, nullptr);
  std::vector<std::string> tables;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)));
  }
  sqlite3_finalize(stmt);
  sqlite3_close(raw);
  CHECK(tables ==
        std::vector<std::string>{"claims", "grasps", "grippers", "meta", "objects", "results", "runs",
                                 "validations"});
}

}  // namespace
}  // namespace grasp::database
