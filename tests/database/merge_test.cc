#include "database/merge.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "database/database_test_common.h"
#include "database/grasp_database.h"

namespace grasp::database {
namespace {

using testing::TempDb;

/// Writes one done object with `grasps` grasps into `db` under the run `config`.
void WriteObject(const std::string& db_path, const std::string& config, const std::string& name,
                 const std::string& hash, int grasps) {
  GraspDatabase db(db_path, OpenMode::kCreate);
  const std::int64_t gripper = db.EnsureGripper({"panda", "parallel_jaw", "name: panda\n"});
  RunRecord run;
  run.config_hash = config;
  run.config_json = "{}";
  run.version = "test";
  const std::int64_t run_id = db.EnsureRun(run, gripper);
  ObjectWrite write;
  write.object.name = name;
  write.object.path = "/" + name + ".obj";
  write.object.content_hash = hash;
  write.result.status = ResultStatus::kDone;
  for (int r = 0; r < grasps; ++r) {
    GraspRecord g;
    g.rank = r;
    g.score = 1.0 / (r + 1);
    g.scores.status = "ok";
    g.grasp_json = "{}";
    write.result.grasps.push_back(g);
  }
  db.WriteObject(run_id, write);
}

TEST_CASE("merge: shards become one database, the first copy wins") {
  TempDb a, b, out;
  WriteObject(a.path(), "run1", "can", "h1", 3);
  WriteObject(a.path(), "run1", "box", "h2", 2);
  WriteObject(b.path(), "run1", "box", "h2", 5);  // a duplicate of a's box
  WriteObject(b.path(), "run2", "mug", "h3", 1);
  CHECK(MergeDatabases(out.path(), {a.path(), b.path()}) == 3);
  GraspDatabase merged(out.path(), OpenMode::kReadOnly);
  CHECK(merged.ReadRuns().size() == 2);
  const std::vector<StoredResult> results = merged.ReadResults({});
  REQUIRE(results.size() == 3);
  CHECK(results[0].object.name == "box");
  CHECK(results[0].result.grasps.size() == 2);  // from a
  CHECK(results[1].object.name == "can");
  CHECK(results[2].object.name == "mug");
  CHECK(results[2].run.config_hash == "run2");
}

TEST_CASE("merge: bad inputs and outputs are refused before anything is written") {
  TempDb a, out;
  WriteObject(a.path(), "run1", "can", "h1", 1);
  CHECK_THROWS_WITH(MergeDatabases(out.path(), {}), Catch::Contains("no input"));
  CHECK_THROWS_WITH(MergeDatabases(out.path(), {a.path(), a.path()}),
                    Catch::Contains("is given twice"));
  CHECK_THROWS_WITH(MergeDatabases(a.path(), {a.path()}), Catch::Contains("exists"));
  CHECK_THROWS_WITH(MergeDatabases("/no/such/dir/x.sqlite", {a.path()}),
                    Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(MergeDatabases(out.path(), {a.path(), "/no/such.sqlite"}),
                    Catch::Contains("no such file"));
  CHECK_FALSE(std::filesystem::exists(out.path()));
}

}  // namespace
}  // namespace grasp::database
