#include "io/eval_json.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_common.h"

namespace grasp::io {
namespace {

using Catch::Contains;

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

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

}  // namespace
}  // namespace grasp::io
