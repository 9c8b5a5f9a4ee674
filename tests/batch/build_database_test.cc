// batch::BuildDatabase: what it plans, skips, replans and cancels, cross-checked against the
// planner called directly on the same objects.

#include "batch/build_database.h"

#include <unistd.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "database/grasp_database.h"
#include "geometry/shapes.h"
#include "io/input_error.h"
#include "io/object_loader.h"
#include "mesh_files.h"
#include "planner/plan.h"
#include "planner/planner_model.h"

namespace grasp::batch {
namespace {

namespace fs = std::filesystem;

/// A fresh directory with objects/ holding three procedural meshes, removed at the end.
class Objects {
 public:
  Objects() {
    static int counter = 0;
    root_ = fs::temp_directory_path() /
            ("grasp_batch_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "objects");
    Write("box", geometry::MakeBox(Eigen::Vector3d(0.05, 0.06, 0.1)));
    Write("cylinder", geometry::MakeCylinder(0.03, 0.1, 24));
    Write("lshape", geometry::MakeLShape(Eigen::Vector3d(0.03, 0.1, 0.02)));
  }
  ~Objects() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  std::string dir() const { return (root_ / "objects").string(); }
  std::string mesh(const std::string& name) const {
    return (root_ / "objects" / (name + ".obj")).string();
  }
  std::string db(const std::string& name) const { return (root_ / name).string(); }

 private:
  void Write(const std::string& name, const geometry::TriangleMesh& mesh) const {
    testing::WriteObj(mesh, this->mesh(name));
  }
  fs::path root_;
};

/// A build of the objects into `db` with small planning options.
BuildRequest Request(const Objects& objects, const std::string& db) {
  BuildRequest request;
  request.meshes = objects.dir();
  request.db = objects.db(db);
  request.setup.gripper = "panda";
  request.setup.params.samples = 60;
  request.setup.params.top = 4;
  request.setup.params.seed = 3;
  request.setup.params.threads = 1;
  request.version = "test";
  return request;
}

/// The stored results by object name.
std::map<std::string, database::StoredResult> Stored(const std::string& db) {
  std::map<std::string, database::StoredResult> out;
  for (database::StoredResult& r :
       database::GraspDatabase(db, database::OpenMode::kReadOnly).ReadResults({})) {
    out[r.object.name] = std::move(r);
  }
  return out;
}

TEST_CASE("a build stores each object's grasps as the planner finds them", "[batch]") {
  Objects objects;
  BuildRequest request = Request(objects, "a.sqlite");
  int starts = 0;
  std::vector<int> finished;
  request.on_start = [&](const BuildResult& r) {
    ++starts;
    CHECK(r.objects == 3);
    CHECK(r.to_plan == 3);
    CHECK(r.run_id > 0);
  };
  request.on_object = [&](const ObjectProgress& p) { finished.push_back(p.finished); };
  const BuildResult result = BuildDatabase(request);
  CHECK(starts == 1);
  CHECK(finished == std::vector<int>{1, 2, 3});
  CHECK_FALSE(result.cancelled);
  CHECK(result.listed == 3);
  CHECK(result.skipped == 0);
  CHECK(result.done + result.failed == 3);
  CHECK(result.claimed_elsewhere == 0);
  CHECK(result.not_planned == 0);

  // the planner called directly on each object, with the same settings, finds the same grasps
  const io::PlanSettings settings = io::ResolvePlanSetup(request.setup);
  const std::map<std::string, database::StoredResult> stored = Stored(request.db);
  REQUIRE(stored.size() == 3);
  long grasps = 0;
  for (const std::string name : {"box", "cylinder", "lshape"}) {
    INFO(name);
    io::ObjectLoadParams load;
    load.meters = true;
    const planner::PlannerModel model(io::LoadObject(objects.mesh(name), load).model,
                                      settings.gripper);
    planner::PlanRequest plan_request;
    plan_request.params = settings.params;
    plan_request.directions = &settings.directions;
    const planner::PlanResult plan = planner::Plan(model, plan_request);
    const database::ObjectResult& r = stored.at(name).result;
    REQUIRE(r.grasps.size() == plan.grasps.size());
    CHECK((r.status == database::ResultStatus::kDone) == !plan.grasps.empty());
    for (std::size_t i = 0; i < plan.grasps.size(); ++i) {
      CHECK(r.grasps[i].score == plan.grasps[i].score);
      CHECK(r.grasps[i].p_OG == plan.grasps[i].candidate.X_OG.translation());
    }
    grasps += static_cast<long>(plan.grasps.size());
  }
  CHECK(result.grasps_written == grasps);
}

TEST_CASE("resume skips complete objects; no resume plans them again", "[batch]") {
  Objects objects;
  BuildRequest request = Request(objects, "b.sqlite");
  const BuildResult first = BuildDatabase(request);
  REQUIRE(first.done + first.failed == 3);
  const auto before = Stored(request.db);

  const BuildResult resumed = BuildDatabase(request);
  CHECK(resumed.run_id == first.run_id);
  CHECK(resumed.skipped == 3);
  CHECK(resumed.to_plan == 0);
  CHECK(resumed.done + resumed.failed == 0);

  // issue 25 item 8: every object planned again, none left to "another build"
  request.params.resume = false;
  const BuildResult again = BuildDatabase(request);
  CHECK(again.skipped == 0);
  CHECK(again.to_plan == 3);
  CHECK(again.done == first.done);
  CHECK(again.failed == first.failed);
  CHECK(again.claimed_elsewhere == 0);
  const auto after = Stored(request.db);
  REQUIRE(after.size() == 3);
  for (const auto& [name, r] : after) {
    INFO(name);
    REQUIRE(r.result.grasps.size() == before.at(name).result.grasps.size());
    for (std::size_t i = 0; i < r.result.grasps.size(); ++i) {
      CHECK(r.result.grasps[i].grasp_json == before.at(name).result.grasps[i].grasp_json);
    }
  }
}

TEST_CASE("shards split the objects; a set cancel flag plans nothing", "[batch]") {
  Objects objects;
  int planned = 0;
  for (const char* shard : {"0/2", "1/2"}) {
    BuildRequest request = Request(objects, std::string("shard") + shard[0] + ".sqlite");
    request.params.shard = shard;
    const BuildResult r = BuildDatabase(request);
    CHECK(r.listed == 3);
    CHECK(r.shard.count == 2);
    planned += r.done + r.failed;
    CHECK(static_cast<int>(Stored(request.db).size()) == r.objects);
  }
  CHECK(planned == 3);

  BuildRequest request = Request(objects, "cancelled.sqlite");
  const std::atomic<bool> cancel{true};
  request.cancel = &cancel;
  const BuildResult r = BuildDatabase(request);
  CHECK(r.cancelled);
  CHECK(r.done + r.failed == 0);
  CHECK(r.not_planned == 3);
  CHECK(Stored(request.db).empty());
  // the next build plans them (no claim was left behind)
  request.cancel = nullptr;
  CHECK(BuildDatabase(request).to_plan == 3);
}

TEST_CASE("bad build input is an InputError before a database is made", "[batch]") {
  Objects objects;
  BuildRequest request = Request(objects, "bad.sqlite");
  request.params.jobs = 0;
  CHECK_THROWS_AS(BuildDatabase(request), io::InputError);
  request.params.jobs = 1;
  request.params.shard = "2/2";
  CHECK_THROWS_WITH(BuildDatabase(request), Catch::Contains("--shard '2/2'"));
  request.params.shard = "";
  request.params.ext = "stl";
  CHECK_THROWS_WITH(BuildDatabase(request), Catch::Contains("no mesh file found"));
  request.params.ext = "obj";
  request.db = objects.db("missing/x.sqlite");
  CHECK_THROWS_WITH(BuildDatabase(request), Catch::Contains("does not exist"));
  // an empty path was an internal error (std::filesystem's, found by test_fuzz_types.py)
  request.db = "";
  CHECK_THROWS_AS(BuildDatabase(request), io::InputError);
  CHECK_THROWS_WITH(BuildDatabase(request), "--db '': an empty path (give the database file)");
  CHECK_FALSE(fs::exists(objects.db("bad.sqlite")));
}

}  // namespace
}  // namespace grasp::batch
