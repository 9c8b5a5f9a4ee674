// Tests of the report page builder's pure parts: file names, cross-section directions, the
// page data against independent evaluations, newtons, and the staged output directory.

#include "report/assets.h"
#include "report/pages.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "evaluator/evaluate.h"
#include "evaluator/object_model.h"
#include "geometry/mesh_io.h"
#include "gripper/forward_kinematics.h"
#include "gripper/kinematic_gripper.h"
#include "io/gripper_yaml.h"
#include "io/io_test_common.h"
#include "io/plan_config.h"
#include "io/plan_document.h"
#include "io/urdf_fixtures.h"

namespace grasp::report {
namespace {

namespace fs = std::filesystem;
using io::testing::CheckMessage;
using io::testing::InputErrorOf;
using io::testing::ScratchDir;

constexpr double kUnitTol = 1e-12;
/// The page rounds its numbers to 7 significant digits.
constexpr double kPageTol = 1e-6;

const std::string kBox = grasp::testing::SourceFile("data/box_2x2x5.obj");

/// A plan document by hand: the paper's box held by its four side contacts (data/
/// box_4contacts.json) with the gripper's frame at the box centre, default params.
Json BoxPlan(const std::string& name, const gripper::Gripper& gripper,
             const std::string& mesh = kBox) {
  const io::PlanSetup setup;
  const io::PlanSettings settings = io::ResolvePlanSetup(setup);
  const evaluator::ObjectModel model =
      evaluator::BuildObjectModel(geometry::LoadMesh(kBox).mesh, kBox);
  planner::PlannedGrasp grasp;
  grasp.candidate.contacts = {{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0)},
                              {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)},
                              {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)},
                              {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)}};
  grasp.candidate.width = 2.0;
  grasp.candidate.opening = 2.02;
  evaluator::EvalWorkspace workspace;
  evaluator::EvalRequest request;
  request.contacts = grasp.candidate.contacts;
  request.directions = &settings.directions;
  request.params = settings.params.eval;
  grasp.metrics = evaluator::Evaluate(model, workspace, request);
  grasp.score = grasp.metrics.min_radius_exact;

  Json doc;
  doc["object"]["name"] = name;
  doc["object"]["mesh"]["path"] = mesh;
  doc["gripper"]["name"] = gripper.name();
  doc["gripper"]["yaml"] = io::GripperToYaml(gripper);
  doc["params"] = io::PlanParamsToJson(setup, settings);
  doc["grasps"] = Json::array({io::PlannedGraspToJson(grasp)});
  return doc;
}

TEST_CASE("report: file names are safe and unique") {
  const std::vector<std::string> names =
      ReportFileNames({"011_banana/textured", "011_banana_textured", "can", "CAN", "index", "",
                       ".hidden", "a b<c>", "can"});
  CHECK(names == std::vector<std::string>{"011_banana_textured", "011_banana_textured_2", "can",
                                          "CAN_2", "index_2", "object", "object.hidden", "a_b_c_",
                                          "can_3"});
  // a long name is cut
  CHECK(ReportFileNames({std::string(500, 'x')})[0].size() == 100);
}

TEST_CASE("report: cross-section directions are unit and lie in their plane") {
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (const auto& plane : planes) {
    const geometry::DirectionSet set = CircleDirections(plane[0], plane[1], 360);
    REQUIRE(set.size() == 360);
    CHECK(std::abs(set.weights.sum() - 4.0 * M_PI) < kUnitTol);
    const int normal = 3 - plane[0] - plane[1];
    for (int i = 0; i < set.size(); ++i) {
      INFO("direction " << i);
      CHECK(std::abs(set.directions.row(i).norm() - 1.0) < kUnitTol);
      CHECK(set.directions(i, normal) == 0.0);
    }
    // the first is the plane's first axis, a quarter turn later its second
    CHECK(set.directions(0, plane[0]) == 1.0);
    CHECK(std::abs(set.directions(90, plane[1]) - 1.0) < kUnitTol);
  }
}

TEST_CASE("report: radii are shown in newtons only with a grip force") {
  CHECK(FormatRadius(0.5, 0.0) == "0.5");
  CHECK(FormatRadius(0.5, 70.0) == "0.5 (35 N)");
  CHECK(FormatRadius(0.04849, 70.0) == "0.04849 (3.394 N)");
  CHECK(FormatRadius(INFINITY, 70.0) == "inf (open)");

  // on the page: the Panda's 70 N gives newtons, the generic gripper none
  const Json panda = ObjectPageData(BoxPlan("box", gripper::MakePandaHand()), "box", {});
  CHECK(panda["grip_force"] == 70.0);
  CHECK(panda["grasps"][0]["text"]["min_radius_exact"].get<std::string>().find(" N)") !=
        std::string::npos);
  CHECK(panda["worst"]["text"].get<std::string>().find(" N)") != std::string::npos);
  const Json generic = ObjectPageData(BoxPlan("box", gripper::MakeGenericJaw()), "box", {});
  CHECK(generic["grip_force"].is_null());
  CHECK(generic["grasps"][0]["text"]["min_radius_exact"].get<std::string>().find("N") ==
        std::string::npos);
  CHECK(generic.dump().find(" N)") == std::string::npos);
  CHECK(panda.dump().find(" N)") != std::string::npos);
}

TEST_CASE("report: the page data matches independent evaluations") {
  const Json plan = BoxPlan("box", gripper::MakePandaHand());
  const Json data = ObjectPageData(plan, "box", {});
  CHECK(data["mesh"]["num_triangles"] == 12);
  CHECK(data["mesh"]["triangles"].size() == 36);
  CHECK(data["grasps"].size() == 1);
  CHECK(data["grasps"][0]["contacts"].size() == 4);
  CHECK(!data["grasps"][0]["outline"]["boxes"].empty());

  // the sections: S on a direction of the circle equals Evaluate on that direction alone
  const evaluator::ObjectModel model =
      evaluator::BuildObjectModel(geometry::LoadMesh(kBox).mesh, kBox);
  const evaluator::EvalParams params;
  std::vector<evaluator::Contact> contacts;
  for (const Json& c : plan["grasps"][0]["contacts"]) {
    evaluator::Contact contact;
    for (int k = 0; k < 3; ++k) {
      contact.p_OC(k) = c["position"][k].get<double>();
      contact.n_C(k) = c["normal"][k].get<double>();
      contact.t_C(k) = c["tangent"][k].get<double>();
    }
    contacts.push_back(contact);
  }
  REQUIRE(data["sections"].size() == 3);
  for (int p = 0; p < 3; ++p) {
    const Json& section = data["sections"][p];
    REQUIRE(section["radius"].size() == 360);
    const int a = section["axes"][0], b = section["axes"][1];
    for (int i : {0, 17, 90, 211, 359}) {
      INFO("plane " << section["plane"] << ", direction " << i);
      geometry::DirectionSet one;
      one.directions = CircleDirections(a, b, 360).directions.row(i);
      one.weights = Eigen::VectorXd::Constant(1, 4.0 * M_PI);
      evaluator::EvalWorkspace workspace;
      evaluator::EvalRequest request;
      request.contacts = contacts;
      request.directions = &one;
      request.params = params;
      request.params.compute_exact = false;
      request.params.compute_volume = false;
      const evaluator::EvalResult result = evaluator::Evaluate(model, workspace, request);
      const double expected = result.surface.radius(0);
      if (std::isinf(expected)) {
        CHECK(section["radius"][i].is_null());
      } else {
        const double page = section["radius"][i].get<double>();
        CHECK(std::abs(page - expected) <= kPageTol * std::abs(expected));
      }
    }
  }

  // the worst disturbance is the document's full evaluation
  const Json& metrics = plan["grasps"][0]["metrics"];
  REQUIRE(data["worst"].is_object());
  CHECK(data["worst"]["vertex"] == metrics["worst_vertex"]);
  const int vertex = data["worst"]["vertex"];
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(data["worst"]["point"][k].get<double>() - model.mesh.vertices(vertex, k)) <
          kPageTol);
  }
  CHECK(std::abs(data["worst"]["value"].get<double>() - metrics["min_radius_exact"].get<double>()) <
        kPageTol * metrics["min_radius_exact"].get<double>());
  // the 3-D surface over the document's 614 directions
  CHECK(data["surface"]["radius"].size() == 614);
  CHECK(data["surface"]["triangles"].size() % 3 == 0);
  CHECK(!data["surface"]["triangles"].empty());
}

TEST_CASE("report: bad documents name the object and field") {
  const gripper::Gripper panda = gripper::MakePandaHand();
  Json plan = BoxPlan("box", panda, "/no/such/mesh.obj");
  CheckMessage(InputErrorOf([&] { ObjectPageData(plan, "box", {}); }),
               {"object 'box'", "/no/such/mesh.obj"});
  plan = BoxPlan("box", panda);
  plan["grasps"] = Json::array();
  CheckMessage(InputErrorOf([&] { ObjectPageData(plan, "box", {}); }),
               {"object 'box'", "no grasps"});
  plan = BoxPlan("box", panda);
  plan.erase("params");
  CheckMessage(InputErrorOf([&] { ObjectPageData(plan, "box", {}); }),
               {"object 'box'", "params", "missing"});
  plan = BoxPlan("box", panda);
  plan["grasps"][0]["pose"]["matrix"] = Json::array({1, 2});
  CheckMessage(InputErrorOf([&] { ObjectPageData(plan, "box", {}); }),
               {"object 'box'", "grasps[0].pose.matrix"});
  plan = BoxPlan("box", panda);
  plan["gripper"]["yaml"] = "name: x\ntype: robotiq\n";
  CheckMessage(InputErrorOf([&] { ObjectPageData(plan, "box", {}); }),
               {"object 'box'", "gripper.yaml", "robotiq"});
  CheckMessage(InputErrorOf([&] { ObjectPageData(Json::array(), "box", {}); }), {"JSON object"});
}

TEST_CASE("report: WriteReport writes every page or nothing") {
  ScratchDir dir;
  const gripper::Gripper panda = gripper::MakePandaHand();
  const std::string out = dir.path("report");

  // two objects whose names clash once made safe
  WriteReport({BoxPlan("box/a", panda), BoxPlan("box_a", panda)}, out, {});
  CHECK(fs::is_regular_file(out + "/index.html"));
  CHECK(fs::is_regular_file(out + "/box_a.html"));
  CHECK(fs::is_regular_file(out + "/box_a_2.html"));
  const std::string index = io::testing::ReadFile(out + "/index.html");
  CHECK(index.find("href=\"box_a_2.html\"") != std::string::npos);
  CHECK(index.find("box/a") != std::string::npos);
  // the data is embedded, nothing is fetched; three.js is embedded whole (its loaders, which
  // the page never calls, name src= and fetch(): the page's own text is checked without it),
  // after its licence note
  std::string page = io::testing::ReadFile(out + "/box_a.html");
  CHECK(std::string(assets::kThreeRevision) == "111");
  CHECK(page.find("<!-- three.js r111 (https://threejs.org)") != std::string::npos);
  CHECK(page.find("MIT licence") != std::string::npos);
  for (const char* script : {assets::kThreeScript, assets::kOrbitControlsScript}) {
    const std::size_t at = page.find(script);
    REQUIRE(at != std::string::npos);
    page.erase(at, std::string(script).size());
  }
  CHECK(page.find("<script type=\"application/json\" id=\"report-data\">") != std::string::npos);
  CHECK(page.find("src=") == std::string::npos);
  CHECK(page.find("href=\"http") == std::string::npos);
  CHECK(page.find("url(") == std::string::npos);
  CHECK(page.find("fetch(") == std::string::npos);

  // an earlier report is replaced
  WriteReport({BoxPlan("box", panda)}, out, {});
  CHECK(fs::is_regular_file(out + "/box.html"));
  CHECK(!fs::exists(out + "/box_a.html"));

  // a failing object leaves the earlier report and no temporary
  CheckMessage(
      InputErrorOf([&] {
        WriteReport({BoxPlan("fine", panda), BoxPlan("bad", panda, "/no/mesh.obj")}, out, {});
      }),
      {"object 'bad'", "/no/mesh.obj"});
  CHECK(fs::is_regular_file(out + "/box.html"));
  CHECK(!fs::exists(out + "/fine.html"));
  CHECK(dir.Names() == std::vector<std::string>{"report"});

  // a directory that holds something else is refused
  fs::create_directories(dir.path("other"));
  dir.Write("other/notes.txt", "mine");
  CheckMessage(InputErrorOf([&] { WriteReport({BoxPlan("box", panda)}, dir.path("other"), {}); }),
               {"other", "holds no report"});
  CHECK(io::testing::ReadFile(dir.path("other/notes.txt")) == "mine");
}

}  // namespace
}  // namespace grasp::report

namespace grasp::report {
namespace {

TEST_CASE("report: a hand's fingertips are drawn where the plan put them") {
  const gripper::Gripper hand = gripper::MakeHand(4, 3.0);  // spans the 2 x 2 box
  Json plan = BoxPlan("box", hand);
  // the fingertips 0.2 out from the four contacts, in G = O (the pose is the identity)
  const std::vector<Eigen::Vector3d> p_GTips = {
      {1.2, 0, 0}, {0, 1.2, 0}, {-1.2, 0, 0}, {0, -1.2, 0}};
  Json tips = Json::array();
  for (const Eigen::Vector3d& p : p_GTips) tips.push_back({p.x(), p.y(), p.z()});
  plan["grasps"][0]["fingertips"] = tips;
  const Json data = ObjectPageData(plan, "box", {});
  const Json& spheres = data["grasps"][0]["outline"]["spheres"];
  REQUIRE(spheres.size() == 4);
  for (int i = 0; i < 4; ++i) {
    INFO("fingertip " << i);
    for (int k = 0; k < 3; ++k) {
      CHECK(std::abs(spheres[i][k].get<double>() - p_GTips[i](k)) < kPageTol);
    }
    CHECK(std::abs(spheres[i][3].get<double>() - hand.hand.tip_radius) < kPageTol);
  }
  // without them (an older document) each contact gets the nearest finger's tip
  plan["grasps"][0].erase("fingertips");
  const Json fallback = ObjectPageData(plan, "box", {});
  CHECK(fallback["grasps"][0]["outline"]["spheres"].size() == 4);
}

}  // namespace
}  // namespace grasp::report

namespace grasp::report {
namespace {

TEST_CASE("report: objects in generically named files are named after their folder") {
  CHECK(ObjectDisplayName("textured", "/data/ycb/011_banana/textured.obj") == "011_banana");
  CHECK(ObjectDisplayName("model", "meshes/mug/model.stl") == "mug");
  CHECK(ObjectDisplayName("can", "data/can.obj") == "can");
  // a name the plan chose itself is kept
  CHECK(ObjectDisplayName("011_banana/textured", "/data/ycb/011_banana/textured.obj") ==
        "011_banana/textured");
  CHECK(ObjectDisplayName("textured", "elsewhere/other.obj") == "textured");
}

TEST_CASE("report: a URDF gripper's parts at the grasp's joints; built-ins' shapes") {
  ScratchDir dir;
  dir.Write("slide_jaw.urdf", grasp::testing::SlideJawUrdf());
  const gripper::Gripper jaw =
      io::LoadGripper(dir.Write("slide.yaml", grasp::testing::SlideJawYaml()));
  Json plan = BoxPlan("box", jaw);
  // the grasp at 10 mm a side: its joints by name, the root where G is
  planner::PlannedGrasp grasp =
      io::PlannedGraspFromJson(io::DocumentNode(plan["grasps"][0], "grasp"), 0, &jaw);
  const gripper::KinematicTree& tree = jaw.kinematic->tree();
  grasp.candidate.q = gripper::JointValuesFromActuated(tree, Eigen::VectorXd::Constant(1, 0.01));
  grasp.candidate.q_open = gripper::JointValuesFromActuated(tree, jaw.kinematic->q_open);
  grasp.candidate.contact_links = {1, 2, 1, 2};
  plan["grasps"][0] = io::PlannedGraspToJson(grasp, &jaw);
  CHECK(plan["grasps"][0]["joints"] == Json::parse(R"({"left_slide": 0.01, "right_slide": 0.01})"));
  CHECK(plan["grasps"][0]["contacts"][0]["link"] == "left");

  const Json data = ObjectPageData(plan, "box", ReportParams{});
  CHECK(data["gripper_drawing"] == "urdf");
  // palm and right: collision boxes; left: its visual box (one mesh, the three boxes equal in
  // size only for the pads)
  REQUIRE(data["grasps"][0]["parts"].size() == 3);
  CHECK(data["gripper_meshes"].size() == 2);
  for (const Json& part : data["grasps"][0]["parts"]) CHECK(part.size() == 14);
  // the left pad at y = q + 5 mm (its box centre), a contact part
  const Json& left = data["grasps"][0]["parts"][1];
  CHECK(left[1] == 1);
  CHECK(left[9].get<double>() == Approx(0.015).margin(kPageTol));
  // the outline: every collision box at the grasp's joints
  CHECK(data["grasps"][0]["outline"]["boxes"].size() == 3);

  // built-ins: the panda's three boxes, shapes
  const Json panda =
      ObjectPageData(BoxPlan("box", gripper::MakePandaHand()), "box", ReportParams{});
  CHECK(panda["gripper_drawing"] == "shapes");
  CHECK(panda["grasps"][0]["parts"].size() == 3);
}

}  // namespace
}  // namespace grasp::report

namespace grasp::report {
namespace {

TEST_CASE("report: validated grasps give the measured-against-predicted points") {
  const gripper::Gripper panda = gripper::MakePandaHand();
  Json plan = BoxPlan("box", panda);
  // three grasps: the first slipped at 9 N, the second did not slip, the third not simulated
  plan["grasps"].push_back(plan["grasps"][0]);
  plan["grasps"].push_back(plan["grasps"][0]);
  for (int i = 0; i < 3; ++i) plan["grasps"][i]["rank"] = i;
  Json setup;
  setup["grip_force"] = 70.0;
  setup["params"]["max_push"] = 3.0;
  Json slipped;
  slipped["status"] = "ok";
  slipped["hold_success"] = true;
  slipped["breaking_force"] = 9.0;
  slipped["predicted_force"] = 12.0;
  slipped["force_ratio"] = 0.75;
  slipped["setup"] = setup;
  Json unslipped = slipped;
  unslipped["hold_success"] = false;
  unslipped["breaking_force"] = nullptr;
  unslipped["force_ratio"] = nullptr;
  plan["grasps"][0]["validation"] = slipped;
  plan["grasps"][1]["validation"] = unslipped;

  const Json data = ObjectPageData(plan, "box", {});
  REQUIRE(data["validation"].is_object());
  CHECK(data["validation"]["validated"] == 2);
  CHECK(data["validation"]["held"] == 1);
  const Json& points = data["validation"]["points"];
  REQUIRE(points.size() == 2);
  CHECK(points[0]["rank"] == 0);
  CHECK(points[0]["breaking_force"] == 9.0);
  CHECK(points[0]["predicted_force"] == 12.0);
  CHECK(points[0]["force_ratio"] == 0.75);
  CHECK(points[0]["push_limit"] == 210.0);  // 3 grip forces of 70 N
  CHECK(points[1]["rank"] == 1);
  CHECK(points[1]["breaking_force"].is_null());
  CHECK(points[1]["hold_success"] == false);
  // the shown grasps carry theirs
  REQUIRE(data["grasps"].size() == 3);
  CHECK(data["grasps"][0]["validation"] == points[0]);
  CHECK(data["grasps"][2]["validation"].is_null());

  // without validations: none, and the index has no simulation column
  const Json plain = ObjectPageData(BoxPlan("box", panda), "box", {});
  CHECK(plain["validation"].is_null());
  CHECK(IndexPageHtml({plain}).find("held in simulation") == std::string::npos);
  const std::string index = IndexPageHtml({data, plain});
  CHECK(index.find("<th>held in simulation</th>") != std::string::npos);
  CHECK(index.find("<td>1 of 2</td>") != std::string::npos);
  CHECK(index.find("<td>not simulated</td>") != std::string::npos);
}

}  // namespace
}  // namespace grasp::report
