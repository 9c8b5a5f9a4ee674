#include "apps/json_io.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "apps/option_parsing.h"
#include "apps_test_common.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::apps {
namespace {

using Catch::Contains;
using testing::CheckMessage;
using testing::InputErrorOf;

constexpr double kTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The error ParseContacts gives for `text` under the name "c.json".
std::string ContactsError(const std::string& text) {
  return InputErrorOf([&] { ParseContacts(text, "c.json"); });
}

/// The keys of a JSON object, in order.
std::vector<std::string> Keys(const Json& json) {
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  return keys;
}

/// Two directions, no triangles: enough for the result serialisation.
geometry::DirectionSet TwoDirections() {
  geometry::DirectionSet set;
  set.directions.resize(2, 3);
  set.directions << 0, 0, 1, 1, 0, 0;
  set.weights = Eigen::VectorXd::Constant(2, 2.0 * M_PI);
  return set;
}

TEST_CASE("ParseContacts reads the contacts form", "[apps][json]") {
  const ContactsFile file = ParseContacts(R"({"contacts": [
      {"position": [1, 2, 3], "normal": [0, 0, -1]},
      {"position": [-1.5, 0, 2e-1], "normal": [0.5, 0, 0], "comment": "ignored"}]})",
                                          "c.json");
  CHECK_FALSE(file.many);
  REQUIRE(file.grasps.size() == 1);
  const GraspInput& grasp = file.grasps[0];
  CHECK(grasp.name.empty());
  REQUIRE(grasp.contacts.size() == 2);
  CHECK_ALL_CLOSE(grasp.contacts[0].p_OC, Eigen::Vector3d(1, 2, 3), kTol);
  CHECK_ALL_CLOSE(grasp.contacts[0].n_C, Eigen::Vector3d(0, 0, -1), kTol);
  // no tangent given: the zero default (the library picks one)
  CHECK_ALL_CLOSE(grasp.contacts[0].t_C, Eigen::Vector3d::Zero(), kTol);
  CHECK_ALL_CLOSE(grasp.contacts[1].p_OC, Eigen::Vector3d(-1.5, 0, 0.2), kTol);
  // normals are not normalised here
  CHECK_ALL_CLOSE(grasp.contacts[1].n_C, Eigen::Vector3d(0.5, 0, 0), kTol);
}

TEST_CASE("ParseContacts reads a tangent", "[apps][json]") {
  const ContactsFile file = ParseContacts(
      R"({"contacts": [{"position": [0, 0, 0], "normal": [0, 0, 1], "tangent": [0, 2, 0]}]})",
      "c.json");
  REQUIRE(file.grasps.size() == 1);
  REQUIRE(file.grasps[0].contacts.size() == 1);
  CHECK_ALL_CLOSE(file.grasps[0].contacts[0].t_C, Eigen::Vector3d(0, 2, 0), kTol);
}

TEST_CASE("ParseContacts reads the grasps form in order", "[apps][json]") {
  const ContactsFile file = ParseContacts(R"({"grasps": [
      {"name": "side grasp", "contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0]}]},
      {"contacts": [{"position": [0, 1, 0], "normal": [0, -1, 0]},
                    {"position": [0, -1, 0], "normal": [0, 1, 0]}]}]})",
                                          "c.json");
  CHECK(file.many);
  REQUIRE(file.grasps.size() == 2);
  CHECK(file.grasps[0].name == "side grasp");
  REQUIRE(file.grasps[0].contacts.size() == 1);
  CHECK_ALL_CLOSE(file.grasps[0].contacts[0].p_OC, Eigen::Vector3d(1, 0, 0), kTol);
  CHECK(file.grasps[1].name.empty());
  REQUIRE(file.grasps[1].contacts.size() == 2);
  CHECK_ALL_CLOSE(file.grasps[1].contacts[1].n_C, Eigen::Vector3d(0, 1, 0), kTol);
}

TEST_CASE("ParseContacts rejects bad documents, naming the file", "[apps][json]") {
  const std::string file = "contacts file 'c.json'";
  SECTION("malformed JSON") {
    CheckMessage(ContactsError(R"({"contacts": [{"position": [1, 0)"), {file, "invalid JSON"});
    // nlohmann's exception id is stripped
    CHECK_THAT(ContactsError("{"), !Contains("[json.exception"));
  }
  SECTION("empty text") { CheckMessage(ContactsError(""), {file, "invalid JSON"}); }
  SECTION("not an object") { CheckMessage(ContactsError("[1, 2]"), {file, "an array of 2"}); }
  SECTION("neither key") {
    CheckMessage(ContactsError(R"({"contact": []})"), {file, "\"contacts\" or a \"grasps\""});
  }
  SECTION("both keys") {
    CheckMessage(ContactsError(R"({"contacts": [], "grasps": []})"), {file, "both"});
  }
  SECTION("an empty contact list") {
    CheckMessage(ContactsError(R"({"contacts": []})"), {file, "contacts is empty"});
  }
  SECTION("contacts not a list") {
    CheckMessage(ContactsError(R"({"contacts": {"position": [0, 0, 0]}})"),
                 {file, "contacts must be an array", "an object"});
  }
  SECTION("a contact that is not an object") {
    CheckMessage(ContactsError(R"({"contacts": [[0, 0, 0]]})"),
                 {file, "contacts[0] must be an object", "an array of 3"});
  }
  SECTION("an empty grasps list") {
    CheckMessage(ContactsError(R"({"grasps": []})"), {file, "grasps is empty"});
  }
  SECTION("grasps not a list") {
    CheckMessage(ContactsError(R"({"grasps": "all"})"),
                 {file, "grasps must be an array", "string \"all\""});
  }
  SECTION("a grasp without contacts") {
    CheckMessage(ContactsError(R"({"grasps": [{"contacts": [{"position": [0, 0, 0],
                                   "normal": [0, 0, 1]}]}, {"name": "x"}]})"),
                 {file, "grasps[1] must be an object with \"contacts\""});
  }
  SECTION("a name that is not a string") {
    CheckMessage(ContactsError(R"({"grasps": [{"name": 3, "contacts": []}]})"),
                 {file, "grasps[0].name must be a string", "number 3"});
  }
  SECTION("an empty contact list in a grasp") {
    CheckMessage(ContactsError(R"({"grasps": [{"contacts": []}]})"),
                 {file, "grasps[0].contacts is empty"});
  }
}

TEST_CASE("ParseContacts names the field and value of a bad contact", "[apps][json]") {
  const std::string file = "contacts file 'c.json'";
  SECTION("a missing position") {
    CheckMessage(ContactsError(R"({"contacts": [{"normal": [0, 0, 1]}]})"),
                 {file, "contacts[0].position is missing"});
  }
  SECTION("a missing normal in the second contact") {
    CheckMessage(ContactsError(R"({"contacts": [{"position": [0, 0, 0], "normal": [0, 0, 1]},
                                                 {"position": [1, 0, 0]}]})"),
                 {file, "contacts[1].normal is missing"});
  }
  SECTION("a wrong array length") {
    CheckMessage(ContactsError(R"({"contacts": [{"position": [0, 0], "normal": [0, 0, 1]}]})"),
                 {file, "contacts[0].position must be an array of 3 numbers", "an array of 2"});
  }
  SECTION("a number instead of an array") {
    CheckMessage(ContactsError(R"({"contacts": [{"position": 0, "normal": [0, 0, 1]}]})"),
                 {file, "contacts[0].position must be an array of 3 numbers", "number 0"});
  }
  SECTION("a string in a position") {
    CheckMessage(
        ContactsError(R"({"contacts": [{"position": [1, "0", 0], "normal": [-1, 0, 0]}]})"),
        {file, "contacts[0].position[1] must be a number", "string \"0\""});
  }
  SECTION("a null deep in the grasps form") {
    CheckMessage(ContactsError(R"({"grasps": [
                   {"contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0]}]},
                   {"contacts": [{"position": [1, 0, 0], "normal": [-1, 0, null]}]}]})"),
                 {file, "grasps[1].contacts[0].normal[2] must be a number", "null"});
  }
  SECTION("a boolean in a normal") {
    CheckMessage(
        ContactsError(R"({"contacts": [{"position": [1, 0, 0], "normal": [true, 0, 0]}]})"),
        {file, "contacts[0].normal[0]", "boolean true"});
  }
  SECTION("a string in a tangent") {
    CheckMessage(ContactsError(R"({"contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0],
                                                 "tangent": [0, "y", 0]}]})"),
                 {file, "contacts[0].tangent[1] must be a number", "string \"y\""});
  }
  SECTION("a short tangent") {
    CheckMessage(ContactsError(R"({"contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0],
                                                 "tangent": [0, 1]}]})"),
                 {file, "contacts[0].tangent must be an array of 3 numbers"});
  }
  SECTION("a number that overflows to infinity") {
    // regression: the message named the value but not the field
    CheckMessage(
        ContactsError(R"({"contacts": [{"position": [1e999, 0, 0], "normal": [-1, 0, 0]}]})"),
        {file, "contacts[0].position[0] is not finite", "'1e999'"});
    CheckMessage(ContactsError(R"({"grasps": [
                   {"contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0]}]},
                   {"name": "g", "contacts": [{"position": [1, 0, 0], "normal": [-1, 0, -1e400]},
                                             {"position": [1, 0, 0], "normal": [-1, 0, 0]}]}]})"),
                 {file, "grasps[1].contacts[0].normal[2] is not finite", "'-1e400'"});
    CheckMessage(ContactsError(R"({"contacts": [{"position": [0, 0, 0], "normal": [0, 0, 1],
                                                 "tangent": [0, 2e308, 0]}]})"),
                 {file, "contacts[0].tangent[1] is not finite", "'2e308'"});
    // even in a key that is otherwise ignored, and at the top level
    CheckMessage(ContactsError(R"({"comment": {"scale": [[1], [2, 3e999]]}, "contacts": []})"),
                 {file, "comment.scale[1][1] is not finite", "'3e999'"});
    CheckMessage(ContactsError("1e999"), {file, "the document is not finite", "'1e999'"});
  }
  SECTION("a long string is shortened") {
    const std::string message = ContactsError(R"({"contacts": [
        {"position": ["abcdefghijklmnopqrstuvwxyz", 0, 0], "normal": [1, 0, 0]}]})");
    CheckMessage(message, {"contacts[0].position[0]", "string \"abcdefghijklmnopqrst...\""});
    CHECK_THAT(message, !Contains("uvwxyz"));
  }
}

TEST_CASE("ReadContactsFile reads a file and rejects bad paths", "[apps][json]") {
  testing::ScratchDir dir;
  const std::string path =
      dir.Write("grasp.json", R"({"contacts": [{"position": [1, 2, 3], "normal": [0, 0, -1]}]})");
  const ContactsFile file = ReadContactsFile(path);
  REQUIRE(file.grasps.size() == 1);
  REQUIRE(file.grasps[0].contacts.size() == 1);
  CHECK_ALL_CLOSE(file.grasps[0].contacts[0].p_OC, Eigen::Vector3d(1, 2, 3), kTol);

  CheckMessage(InputErrorOf([&] { ReadContactsFile(dir.path("none.json")); }),
               {"contacts file '" + dir.path("none.json") + "'", "does not exist"});
  CheckMessage(InputErrorOf([&] { ReadContactsFile(dir.root()); }),
               {"contacts file '" + dir.root() + "'", "is a directory"});
  // parse errors name the path
  const std::string bad = dir.Write("bad.json", "{");
  CheckMessage(InputErrorOf([&] { ReadContactsFile(bad); }),
               {"contacts file '" + bad + "'", "invalid JSON"});
}

TEST_CASE("Number and Vector turn non-finite values into null", "[apps][json]") {
  CHECK(Number(1.5) == Json(1.5));
  CHECK(Number(0.0) == Json(0.0));
  CHECK(Number(kInf).is_null());
  CHECK(Number(-kInf).is_null());
  CHECK(Number(kNaN).is_null());
  const Json v = Vector(Eigen::Vector3d(1.0, kNaN, -kInf));
  REQUIRE(v.is_array());
  REQUIRE(v.size() == 3);
  CHECK(v[0] == Json(1.0));
  CHECK(v[1].is_null());
  CHECK(v[2].is_null());
  CHECK(Vector(Eigen::VectorXd()).dump() == "[]");
}

TEST_CASE("DumpJson: one key per line, flat arrays on one line", "[apps][json]") {
  Json doc;
  doc["b"] = 1;
  doc["a"] = Vector(Eigen::Vector3d(0.5, kNaN, 2.0));
  doc["nested"]["x"] = "text";
  doc["nested"]["empty"] = Json::object();
  doc["list"] = Json::array({Vector(Eigen::Vector2d(1, 2)), Vector(Eigen::Vector2d(3, 4))});
  doc["flags"] = Json::array({true, nullptr, "s"});
  doc["none"] = Json::array();
  const std::string expected =
      "{\n"
      "  \"b\": 1,\n"
      "  \"a\": [0.5, null, 2.0],\n"
      "  \"nested\": {\n"
      "    \"x\": \"text\",\n"
      "    \"empty\": {}\n"
      "  },\n"
      "  \"list\": [\n"
      "    [1.0, 2.0],\n"
      "    [3.0, 4.0]\n"
      "  ],\n"
      "  \"flags\": [true, null, \"s\"],\n"
      "  \"none\": []\n"
      "}\n";
  CHECK(DumpJson(doc) == expected);
  CHECK(DumpJson(Json(3)) == "3\n");
}

TEST_CASE("DumpJson writes doubles that read back exactly", "[apps][json]") {
  Json doc;
  doc["values"] = Vector(Eigen::Vector3d(0.1 + 0.2, 1.0 / 3.0, 6.02214076e23));
  const nlohmann::json back = nlohmann::json::parse(DumpJson(doc));
  CHECK(back["values"][0].get<double>() == 0.1 + 0.2);
  CHECK(back["values"][1].get<double>() == 1.0 / 3.0);
  CHECK(back["values"][2].get<double>() == 6.02214076e23);
}

TEST_CASE("ResultToJson writes every field, non-finite numbers as null", "[apps][json]") {
  evaluator::EvalResult result;
  result.status = evaluator::EvalStatus::kOk;
  result.force_closure = true;
  result.offset_resistible = true;
  result.num_hyperplanes = 416;
  result.epsilon = 0.07;
  result.torque_scale = 0.25;
  result.gws_volume = 6e-4;
  result.min_radius = kInf;  // no direction eligible
  result.min_radius_exact = kNaN;
  result.worst_direction = Eigen::Vector3d::Zero();  // no minimum
  result.worst_vertex = -1;
  result.closed = false;
  result.volume = 0.0;
  result.volume_method = evaluator::VolumeMethod::kNone;
  result.num_directions = 2;
  result.num_vertices = 8;
  result.centroid = Eigen::Vector3d(0, 0, 0.5);
  const geometry::DirectionSet directions = TwoDirections();
  const Eigen::VectorXd radius = Eigen::Vector2d(0.125, kInf);
  GraspInput grasp;
  grasp.contacts.resize(4);

  const Json json = ResultToJson(result, grasp, directions, radius);
  // the documented fields in the documented order; name and message only when given
  CHECK(Keys(json) ==
        std::vector<std::string>{"status", "num_contacts", "force_closure", "offset_resistible",
                                 "num_hyperplanes", "epsilon", "torque_scale", "gws_volume",
                                 "min_radius", "min_radius_exact", "worst_direction",
                                 "worst_vertex", "closed", "volume", "volume_method",
                                 "num_directions", "num_vertices", "centroid", "surface"});
  CHECK(json["status"] == "ok");
  CHECK(json["num_contacts"] == 4);
  CHECK(json["force_closure"] == true);
  CHECK(json["offset_resistible"] == true);
  CHECK(json["num_hyperplanes"] == 416);
  CHECK(json["epsilon"] == Json(0.07));
  CHECK(json["torque_scale"] == Json(0.25));
  CHECK(json["gws_volume"] == Json(6e-4));
  CHECK(json["min_radius"].is_null());
  CHECK(json["min_radius_exact"].is_null());
  CHECK(json["worst_direction"].is_null());
  CHECK(json["worst_vertex"].is_null());
  CHECK(json["closed"] == false);
  CHECK(json["volume_method"] == "none");
  CHECK(json["num_directions"] == 2);
  CHECK(json["num_vertices"] == 8);
  CHECK(json["centroid"].dump() == "[0.0,0.0,0.5]");
  CHECK(Keys(json["surface"]) == std::vector<std::string>{"directions", "radius"});
  CHECK(json["surface"]["directions"].dump() == "[[0.0,0.0,1.0],[1.0,0.0,0.0]]");
  CHECK(json["surface"]["radius"].dump() == "[0.125,null]");
  // the text is valid JSON without NaN or infinity
  const std::string text = DumpJson(json);
  CHECK_THAT(text, !Contains("nan") && !Contains("inf") && !Contains("NaN"));
  CHECK(nlohmann::json::parse(text)["min_radius"].is_null());
}

TEST_CASE("ResultToJson writes name, message and the worst point when there are some",
          "[apps][json]") {
  evaluator::EvalResult result;
  result.status = evaluator::EvalStatus::kHullFailed;
  result.message = "qhull said no";
  result.worst_direction = Eigen::Vector3d(0, 0, -1);
  result.worst_vertex = 3;
  result.volume_method = evaluator::VolumeMethod::kQuadrature;
  GraspInput grasp;
  grasp.name = "side grasp";
  grasp.contacts.resize(2);
  const Json json =
      ResultToJson(result, grasp, TwoDirections(), Eigen::VectorXd());  // radius unknown
  const std::vector<std::string> keys = Keys(json);
  REQUIRE(keys.size() >= 3);
  CHECK(keys[0] == "name");
  CHECK(keys[1] == "status");
  CHECK(keys[2] == "message");
  CHECK(json["name"] == "side grasp");
  CHECK(json["status"] == "hull_failed");
  CHECK(json["message"] == "qhull said no");
  CHECK(json["worst_direction"].dump() == "[0.0,0.0,-1.0]");
  CHECK(json["worst_vertex"] == 3);
  CHECK(json["volume_method"] == "quadrature");
  CHECK(json["surface"]["radius"].dump() == "[]");
}

TEST_CASE("SurfaceRadius: the surface, zeros for a zero S, or nothing", "[apps][json]") {
  const geometry::DirectionSet directions = TwoDirections();
  evaluator::EvalResult result;
  SECTION("a surface per direction is written as is") {
    result.status = evaluator::EvalStatus::kOk;
    result.surface.radius = Eigen::Vector2d(0.5, kInf);
    const Eigen::VectorXd radius = SurfaceRadius(result, directions);
    REQUIRE(radius.size() == 2);
    CHECK(radius(0) == 0.5);
    CHECK(radius(1) == kInf);
  }
  SECTION("a flat wrench set or an offset not resistible: zero everywhere") {
    for (const auto status :
         {evaluator::EvalStatus::kWrenchSetFlat, evaluator::EvalStatus::kOffsetNotResistible}) {
      result.status = status;
      const Eigen::VectorXd radius = SurfaceRadius(result, directions);
      CHECK(radius.size() == 2);
      CHECK(radius.isZero());
    }
  }
  SECTION("a failed hull: nothing known") {
    result.status = evaluator::EvalStatus::kHullFailed;
    CHECK(SurfaceRadius(result, directions).size() == 0);
  }
  SECTION("a surface of the wrong size is not written") {
    result.status = evaluator::EvalStatus::kOk;
    result.surface.radius = Eigen::VectorXd::Ones(3);
    CHECK(SurfaceRadius(result, directions).size() == 0);
  }
}

TEST_CASE("MeshToJson describes the box", "[apps][json]") {
  // a 2 x 2 x 5 box centred at the origin: area 2 (4 + 10 + 10), volume 20
  const evaluator::ObjectModel model =
      evaluator::BuildObjectModel(geometry::MakeBox(Eigen::Vector3d(2, 2, 5)), "box");
  geometry::MeshLoadReport report;
  report.input_vertices = 36;
  report.input_faces = 12;
  report.merged_vertices = 28;
  const Json json = MeshToJson("box.obj", report, model);
  CHECK(Keys(json) ==
        std::vector<std::string>{"path", "vertices", "triangles", "closed", "boundary_edges",
                                 "non_manifold_edges", "inconsistent_edges", "input_vertices",
                                 "input_faces", "merged_vertices", "dropped_degenerate",
                                 "dropped_lines_points", "unused_vertices", "area", "volume",
                                 "centroid", "centroid_kind", "r_max", "hull_vertices"});
  CHECK(json["path"] == "box.obj");
  CHECK(json["vertices"] == 8);
  CHECK(json["triangles"] == 12);
  CHECK(json["closed"] == true);
  CHECK(json["boundary_edges"] == 0);
  CHECK(json["input_vertices"] == 36);
  CHECK(json["merged_vertices"] == 28);
  CHECK(json["area"].get<double>() == Approx(48.0).epsilon(kTol));
  CHECK(json["volume"].get<double>() == Approx(20.0).epsilon(kTol));
  REQUIRE(json["centroid"].size() == 3);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(json["centroid"][i].get<double>()) < kTol);
  CHECK(json["centroid_kind"] == "volume");
  CHECK(json["r_max"].get<double>() == Approx(std::sqrt(1.0 + 1.0 + 6.25)).epsilon(kTol));
  CHECK(json["hull_vertices"] == 8);
}

}  // namespace
}  // namespace grasp::apps
