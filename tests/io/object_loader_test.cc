#include "io/object_loader.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "geometry/shapes.h"
#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

constexpr double kTol = 1e-12;

/// The keys of a JSON object, in order.
std::vector<std::string> Keys(const Json& json) {
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  return keys;
}

TEST_CASE("MeshToJson describes the box", "[apps][json]") {
  // a 2 x 2 x 5 box centred at the origin: area 2 (4 + 10 + 10), volume 20
  LoadedObject object;
  object.path = "box.obj";
  object.model = evaluator::BuildObjectModel(geometry::MakeBox(Eigen::Vector3d(2, 2, 5)), "box");
  object.report.input_vertices = 36;
  object.report.input_faces = 12;
  object.report.merged_vertices = 28;
  const Json json = MeshToJson(object);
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
}  // namespace grasp::io
