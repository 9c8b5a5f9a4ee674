// End-to-end tests of `grasp plan --scene`: grasps beside a wall, in a bin and inside an
// enclosure, checked against the gripper as `--scene-out` draws it (not through the planner's
// collision calls), and bad scene files.

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_test.h"
#include "test_common.h"

namespace {

/// The can: radius 33 mm about z, from z = 0 to 0.12 m.
std::string Can() { return grasp::testing::SourceFile("data/can.obj"); }

/// The vertices of a scene PLY that are not the object's (grey 200 200 200): the grippers'.
std::vector<Eigen::Vector3d> GripperVertices(const std::string& ply) {
  std::ifstream in(ply);
  std::string line;
  int vertices = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoi(line.substr(15));
  }
  std::vector<Eigen::Vector3d> out;
  for (int v = 0; v < vertices && std::getline(in, line); ++v) {
    std::istringstream row(line);
    Eigen::Vector3d p;
    int r = 0, g = 0, b = 0;
    row >> p.x() >> p.y() >> p.z() >> r >> g >> b;
    if (!(r == 200 && g == 200 && b == 200)) out.push_back(p);
  }
  return out;
}

/// Plans the scene `text` (written to in/scene.yaml) with the Panda; returns the document and
/// fills `ply` with the scene PLY's path.
json PlanScene(const Scratch& scratch, const std::string& text, int samples, Run* run,
               const std::string& extra = "") {
  const std::string scene = scratch.Write("scene.yaml", text);
  *run =
      RunGrasp(scratch, "plan --scene " + Quote(scene) + " --samples " + std::to_string(samples) +
                            " --top 10 --threads 1 --out " + Quote(scratch.out("plan.json")) +
                            " --scene-out " + Quote(scratch.out("scene.ply")) + " " + extra);
  INFO("stderr: " << run->err);
  REQUIRE(run->code == 0);
  return json::parse(ReadFile(scratch.out("plan.json")));
}

}  // namespace

TEST_CASE("grasp plan --scene: beside a wall 5 mm away, no gripper reaches into it",
          "[apps][plan][scene]") {
  Scratch scratch;
  // a slab from x = 0.038 (5 mm from the can) to 0.538, 2 m wide and tall: the free side is
  // x < 0.038, so every point of a gripper that misses the wall has x < 0.038
  const std::string text = "object: {mesh: " + Can() +
                           ", pose: [0, 0, 0, 1, 0, 0, 0]}\n"
                           "obstacles:\n  - {box: [0.5, 2, 2], pose: [0.288, 0, 0, 1, 0, 0, 0]}\n"
                           "support: {plane: [0, 0, 1, 0]}\n";
  Run run;
  const json doc = PlanScene(scratch, text, 400, &run);
  REQUIRE(!doc["grasps"].empty());
  CHECK(doc["stats"]["rejections"]["collision_obstacle"].get<int>() > 0);
  // validate simulates the scene (the lift goes up along the wall: it is not blocked)
  const Run validate = RunGrasp(scratch, "validate --plan " + Quote(scratch.out("plan.json")) +
                                             " --top 1 --shake-cycles 1 --push-rate 20 --out " +
                                             Quote(scratch.root("v.json")));
  INFO("validate: " << validate.err);
  CHECK(validate.code == 0);
  CHECK(validate.err.find("not simulated") == std::string::npos);
  const json simulated = json::parse(ReadFile(scratch.root("v.json")));
  CHECK(simulated["objects"][0]["scene"] == scratch.in("scene.yaml"));
  CHECK(simulated["objects"][0]["validations"][0]["status"] != "blocked");
  // a scene changed since the plan is refused
  scratch.Write("scene.yaml", text + "  # edited\nframe: other\n");
  const Run changed = RunGrasp(scratch, "validate --plan " + Quote(scratch.out("plan.json")) +
                                            " --top 1 --out " + Quote(scratch.root("w.json")));
  grasp::apps::testing::CheckErrorLine(changed, "grasp validate: error: ",
                                       "is not the one the plan was made in");
  CHECK_FALSE(fs::exists(scratch.root("w.json")));
  CHECK(doc["scene"]["obstacles"].size() == 1);
  CHECK(doc["scene"]["support"] == json({0.0, 0.0, 1.0, 0.0}));
  // the grippers at their grasps, and along their approach from the standoff (0.05 m back
  // along -z_G: the segment's ends bound it)
  const std::vector<Eigen::Vector3d> vertices = GripperVertices(scratch.out("scene.ply"));
  REQUIRE(vertices.size() == 24 * doc["grasps"].size());  // 3 boxes per Panda grasp
  for (std::size_t g = 0; g < doc["grasps"].size(); ++g) {
    const json& grasp = doc["grasps"][g];
    const Eigen::Vector3d z_G(grasp["approach"][0], grasp["approach"][1], grasp["approach"][2]);
    for (int k = 0; k < 24; ++k) {
      const Eigen::Vector3d& p = vertices[24 * g + k];
      CHECK(p.x() < 0.038 + 1e-6);
      CHECK((p - 0.05 * z_G).x() < 0.038 + 1e-6);
      CHECK(p.z() > -1e-6);  // above the support
    }
    // X_WG is X_OG (O = W here). The PLY draws the jaw open (at `opening`): the closed jaw
    // lies within its convex hull, so it is at least as far from the wall, and at most half
    // the pads' stroke farther
    CHECK(grasp["X_WG"] == grasp["pose"]["matrix"]);
    double gap = 1.0;
    for (int k = 0; k < 24; ++k) gap = std::min(gap, 0.038 - vertices[24 * g + k].x());
    const double stroke = 0.5 * (grasp["opening"].get<double>() - grasp["width"].get<double>());
    CHECK(grasp["clearance"].get<double>() >= gap - 1e-6);
    CHECK(grasp["clearance"].get<double>() <= gap + stroke + 1e-6);
  }
}

TEST_CASE("grasp plan --scene: in a bin only top grasps remain, in an enclosure none",
          "[apps][plan][scene]") {
  Scratch scratch;
  // walls 30 mm from the can, 150 mm tall (the can is 120 mm): the palm fits above them only
  const std::string bin = "object: {mesh: " + Can() +
                          ", pose: [0, 0, 0, 1, 0, 0, 0]}\n"
                          "obstacles:\n"
                          "  - {box: [0.01, 0.146, 0.15], pose: [0.068, 0, 0.075, 1, 0, 0, 0]}\n"
                          "  - {box: [0.01, 0.146, 0.15], pose: [-0.068, 0, 0.075, 1, 0, 0, 0]}\n"
                          "  - {box: [0.146, 0.01, 0.15], pose: [0, 0.068, 0.075, 1, 0, 0, 0]}\n"
                          "  - {box: [0.146, 0.01, 0.15], pose: [0, -0.068, 0.075, 1, 0, 0, 0]}\n"
                          "support: {plane: [0, 0, 1, 0]}\n";
  Run run;
  const json doc = PlanScene(scratch, bin, 1000, &run);
  REQUIRE(!doc["grasps"].empty());
  for (const json& g : doc["grasps"]) CHECK(g["approach"][2].get<double>() < -0.9);

  // a box around the whole can: no grasp, exit 0 with the no-grasp warning
  const std::string enclosure = "object: {mesh: " + Can() +
                                ", pose: [0, 0, 0, 1, 0, 0, 0]}\n"
                                "obstacles:\n  - {box: [0.5, 0.5, 0.5], pose: [0, 0, 0.06, 1, 0, "
                                "0, 0]}\n";
  const json none = PlanScene(scratch, enclosure, 200, &run);
  CHECK(none["grasps"].empty());
  CHECK_THAT(run.err, Catch::Contains("no force-closure, collision-free grasp"));
  CHECK_THAT(run.err, Catch::Contains("obstacles[0] (box) meets the object"));
}

TEST_CASE("grasp plan --scene: the object's pose in W, and a config's scene key",
          "[apps][plan][scene]") {
  Scratch scratch;
  // the can lying on its side at W (1, 2, 0.033): O's z along W's x
  const std::string text = "object: {mesh: " + Can() +
                           ", pose: [1, 2, 0.033, 0.7071067811865476, 0, 0.7071067811865476, 0]}\n"
                           "support: {plane: [0, 0, 1, 0]}\n";
  Run run;
  const json doc = PlanScene(scratch, text, 300, &run);
  REQUIRE(!doc["grasps"].empty());
  for (const json& g : doc["grasps"]) {
    Eigen::Matrix4d X_WG, X_OG;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        X_WG(i, j) = g["X_WG"][i][j];
        X_OG(i, j) = g["pose"]["matrix"][i][j];
      }
    }
    // X_WG = X_WO X_OG
    Eigen::Matrix4d X_WO = Eigen::Matrix4d::Identity();
    X_WO.block<3, 3>(0, 0) << 0, 0, 1, 0, 1, 0, -1, 0, 0;
    X_WO.block<3, 1>(0, 3) << 1, 2, 0.033;
    CHECK((X_WG - X_WO * X_OG).cwiseAbs().maxCoeff() < 1e-9);
    // the grasp centre above the support
    CHECK(X_WG(2, 3) > 0.0);
    CHECK(g["clearance"].is_null());  // no obstacles
  }
  // the same scene from a planning config's `scene` key (relative to the config)
  const std::string config = scratch.Write("config.yaml", "scene: scene.yaml\nsamples: 300\n");
  const Run from_config =
      RunGrasp(scratch, "plan --config " + Quote(config) + " --top 10 --threads 1 --quiet --out " +
                            Quote(scratch.out("config_plan.json")));
  REQUIRE(from_config.code == 0);
  const json again = json::parse(ReadFile(scratch.out("config_plan.json")));
  CHECK(again["grasps"] == doc["grasps"]);
  CHECK(again["params"]["scene"] == scratch.in("scene.yaml"));
}

TEST_CASE("grasp plan --scene: bad scenes and conflicts are one line, exit 2, no output",
          "[apps][plan][scene]") {
  Scratch scratch;
  const std::string object = "object: {mesh: " + Can() + ", pose: [0, 0, 0, 1, 0, 0, 0]}\n";
  struct Case {
    std::string scene, extra, expected;
  };
  const Case cases[] = {
      {"object: {mesh: " + Can() + ", pose: [0, 0, 0, 2, 0, 0, 0]}\n", "", "object.pose"},
      {object + "obstacles:\n  - {box: [0.1, 0.1], pose: [0, 0, 0, 1, 0, 0, 0]}\n", "",
       "obstacles[0].box"},
      {object + "support: {plane: [0, 0, 1, 0]}\n", "--table 0,0,1,0", "--table"},
      {object, "--mesh " + Quote(Can()), "--mesh"},
      {"object: {mesh: nowhere.obj, pose: [0, 0, 0, 1, 0, 0, 0]}\n", "", "nowhere.obj"},
      {object + "obstacles:\n  - {mesh: nowhere.obj, pose: [0, 0, 0, 1, 0, 0, 0]}\n", "",
       "obstacles[0]"},
  };
  for (const Case& c : cases) {
    INFO(c.scene << c.extra);
    const std::string scene = scratch.Write("bad.yaml", c.scene);
    const Run run = RunGrasp(scratch, "plan --scene " + Quote(scene) + " " + c.extra +
                                          " --samples 10 --out " + Quote(scratch.out("p.json")));
    grasp::apps::testing::CheckErrorLine(run, "grasp plan: error: ", c.expected);
    CHECK(scratch.OutFiles().empty());
  }
  const Run no_mesh = RunGrasp(scratch, "plan --samples 10");
  grasp::apps::testing::CheckErrorLine(no_mesh, "grasp plan: error: ", "--mesh");
  // only grasp plan reads a scene: a config naming one is refused by the others
  const std::string config = scratch.Write("config.yaml", "scene: bad.yaml\n");
  fs::create_directories(scratch.in("objects"));
  const Run db =
      RunGrasp(scratch, "db build --meshes " + Quote(scratch.in("objects")) + " --db " +
                            Quote(scratch.out("db.sqlite")) + " --config " + Quote(config));
  grasp::apps::testing::CheckErrorLine(db, "grasp db build: error: ", "scene");
  CHECK(scratch.OutFiles().empty());
}

TEST_CASE("grasp db build --scenes: one object per scene, its grasps those of grasp plan --scene, "
          "its key covering every file the scene names",
          "[apps][db][scene]") {
  Scratch scratch;
  fs::create_directories(scratch.in("scenes"));
  fs::copy_file(Can(), scratch.in("can.obj"));
  // the can by a wall, and the can lying on its side on a table (no obstacle)
  scratch.Write("scenes/wall.yaml",
                "object: {mesh: ../can.obj, pose: [0, 0, 0, 1, 0, 0, 0]}\n"
                "obstacles:\n  - {box: [0.02, 0.4, 0.3], pose: [0.048, 0, 0.15, 1, 0, 0, 0]}\n"
                "support: {plane: [0, 0, 1, 0]}\n");
  scratch.Write("scenes/lying.yaml",
                "object: {mesh: ../can.obj, pose: [0, 0, 0.033, 0.7071067811865476, "
                "0.7071067811865476, 0, 0]}\nsupport: {plane: [0, 0, 1, 0]}\n");
  const std::string options = " --samples 150 --top 4 --threads 1 ";
  const std::string db = Quote(scratch.out("db.sqlite"));
  const Run build =
      RunGrasp(scratch, "db build --scenes " + Quote(scratch.in("scenes")) + " --db " + db + options);
  INFO("build: " << build.err << build.out);
  REQUIRE(build.code == 0);
  CHECK(build.out.find("2 objects done, 0 failed") != std::string::npos);
  const Run query = RunGrasp(scratch, "db query --db " + db);
  REQUIRE(query.code == 0);
  const json docs = json::parse(query.out);
  REQUIRE(docs.size() == 2);
  for (const json& stored : docs) {
    const std::string name = stored["object"]["name"];
    INFO("scene " << name);
    const std::string scene = scratch.in("scenes/" + name + ".yaml");
    const Run plan = RunGrasp(scratch, "plan --quiet --scene " + Quote(scene) + options +
                                           "--out " + Quote(scratch.root(name + ".json")));
    REQUIRE(plan.code == 0);
    json planned = json::parse(ReadFile(scratch.root(name + ".json")));
    REQUIRE(!planned["grasps"].empty());
    // the stored grasps are the planned ones but for the scene's per-grasp fields
    for (json& g : planned["grasps"]) {
      g.erase("X_WG");
      g.erase("clearance");
    }
    CHECK(stored["grasps"] == planned["grasps"]);
    CHECK(stored["scene"] == planned["scene"]);
    CHECK(stored["params"]["table"] == planned["params"]["table"]);
    CHECK(stored["params"]["scene"] == fs::absolute(scene).lexically_normal().string());
  }
  // resume: nothing to do; the object mesh edited: both scenes planned again
  const Run again =
      RunGrasp(scratch, "db build --scenes " + Quote(scratch.in("scenes")) + " --db " + db + options);
  CHECK(again.out.find("0 objects done, 0 failed, 2 already complete") != std::string::npos);
  { std::ofstream(scratch.in("can.obj"), std::ios::app) << "# edited\n"; }
  const Run edited =
      RunGrasp(scratch, "db build --scenes " + Quote(scratch.in("scenes")) + " --db " + db + options);
  CHECK(edited.out.find("2 objects done, 0 failed, 0 already complete") != std::string::npos);
  // --meshes and --scenes: give one
  const Run both = RunGrasp(scratch, "db build --scenes " + Quote(scratch.in("scenes")) +
                                         " --meshes " + Quote(scratch.in("scenes")) + " --db " +
                                         Quote(scratch.out("other.sqlite")));
  grasp::apps::testing::CheckErrorLine(both, "grasp db build: error: ", "both given");
  CHECK_FALSE(fs::exists(scratch.out("other.sqlite")));
}

TEST_CASE("grasp scene generate: settled tabletop scenes, the same for a seed, that grasp plan "
          "reads",
          "[apps][scene]") {
  Scratch scratch;
  fs::create_directories(scratch.in("objects"));
  fs::copy_file(Can(), scratch.in("objects/can.obj"));
  fs::copy_file(grasp::testing::SourceFile("data/bracket.obj"), scratch.in("objects/bracket.obj"));
  const std::string objects = Quote(scratch.in("objects"));
  const Run first = RunGrasp(scratch, "scene generate --objects " + objects +
                                          " --count 2 --seed 5 --out " + Quote(scratch.out("a")));
  INFO("stderr: " << first.err);
  REQUIRE(first.code == 0);
  const Run second = RunGrasp(scratch, "scene generate --objects " + objects +
                                           " --count 2 --seed 5 --out " + Quote(scratch.out("b")));
  REQUIRE(second.code == 0);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(scratch.out("a"))) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  // two arrangements of both objects: a scene per object of each
  REQUIRE(names == std::vector<std::string>({"scene_0000_bracket.yaml", "scene_0000_can.yaml",
                                             "scene_0001_bracket.yaml", "scene_0001_can.yaml"}));
  for (const std::string& name : names) {
    CHECK(ReadFile(scratch.out("a/" + name)) == ReadFile(scratch.out("b/" + name)));
  }
  const Run other = RunGrasp(scratch, "scene generate --objects " + objects +
                                          " --count 2 --seed 6 --out " + Quote(scratch.out("c")));
  REQUIRE(other.code == 0);
  CHECK(ReadFile(scratch.out("c/scene_0000_can.yaml")) !=
        ReadFile(scratch.out("a/scene_0000_can.yaml")));
  // each file plans: the other object is the obstacle, the table the support
  const Run plan = RunGrasp(scratch, "plan --quiet --scene " +
                                         Quote(scratch.out("a/scene_0000_can.yaml")) +
                                         " --samples 200 --top 4 --out " + Quote(scratch.root("p.json")));
  INFO("plan: " << plan.err);
  REQUIRE(plan.code == 0);
  const json doc = json::parse(ReadFile(scratch.root("p.json")));
  CHECK(doc["scene"]["obstacles"].size() == 1);
  CHECK(doc["scene"]["support"] == json({0.0, 0.0, 1.0, 0.0}));
  // bad input: one line, exit 2, nothing written
  const Run bad = RunGrasp(scratch, "scene generate --objects " + objects +
                                        " --min-objects 3 --max-objects 2 --out " +
                                        Quote(scratch.out("d")));
  grasp::apps::testing::CheckErrorLine(bad, "grasp scene generate: error: ", "--max-objects");
  CHECK_FALSE(fs::exists(scratch.out("d")));
  const Run none = RunGrasp(scratch, "scene generate --objects " + Quote(scratch.in("nowhere")) +
                                         " --out " + Quote(scratch.out("e")));
  grasp::apps::testing::CheckErrorLine(none, "grasp scene generate: error: ", "nowhere");
}
