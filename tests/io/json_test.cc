#include "io/json.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_common.h"

namespace grasp::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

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

}  // namespace
}  // namespace grasp::io
