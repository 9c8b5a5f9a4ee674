#include "io/object_loader.h"

#include <iomanip>
#include <sstream>

#include "geometry/mesh_check.h"
#include "io/input_file.h"

namespace grasp::io {
namespace {

/// Farther than this from the centroid (in file units) a planned object is probably not in
/// meters.
constexpr double kMetersReach = 2.0;

}  // namespace

LoadedObject LoadObject(const std::string& path, const ObjectLoadParams& params) {
  CheckInputFile(path, "mesh file");
  geometry::LoadedMesh loaded = geometry::LoadMesh(path);
  LoadedObject object;
  object.path = path;
  object.report = loaded.report;
  object.model = evaluator::BuildObjectModel(std::move(loaded.mesh), path);
  const std::string topology = geometry::TopologyWarning(object.model.topology);
  if (!topology.empty()) object.warnings.push_back("mesh '" + path + "': " + topology);
  if (params.meters && object.model.r_max > kMetersReach) {
    std::ostringstream reach;
    reach << std::setprecision(3) << object.model.r_max;
    object.warnings.push_back("mesh '" + path + "' reaches " + reach.str() +
                              " units from its centroid: lengths are taken as meters (is it in "
                              "millimetres?)");
  }
  return object;
}

Json MeshToJson(const LoadedObject& object) {
  const evaluator::ObjectModel& model = object.model;
  const geometry::MeshLoadReport& report = object.report;
  Json mesh;
  mesh["path"] = object.path;
  mesh["vertices"] = model.mesh.num_vertices();
  mesh["triangles"] = model.mesh.num_triangles();
  mesh["closed"] = model.closed();
  mesh["boundary_edges"] = model.topology.boundary_edges;
  mesh["non_manifold_edges"] = model.topology.non_manifold_edges;
  mesh["inconsistent_edges"] = model.topology.inconsistent_edges;
  mesh["input_vertices"] = report.input_vertices;
  mesh["input_faces"] = report.input_faces;
  mesh["merged_vertices"] = report.merged_vertices;
  mesh["dropped_degenerate"] = report.dropped_degenerate;
  mesh["dropped_lines_points"] = report.dropped_lines_points;
  mesh["unused_vertices"] = report.unused_vertices;
  mesh["area"] = Number(model.mass.area);
  mesh["volume"] = Number(model.mass.volume);
  mesh["centroid"] = Vector(model.p_OR);
  mesh["centroid_kind"] = model.mass.volume_centroid ? "volume" : "area";
  mesh["r_max"] = Number(model.r_max);
  mesh["hull_vertices"] = static_cast<int>(model.hull_vertices.size());
  return mesh;
}

}  // namespace grasp::io
