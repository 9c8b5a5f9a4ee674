#include "io/object_loader.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "common/format.h"
#include "geometry/mesh_check.h"
#include "io/input_error.h"
#include "io/input_file.h"

namespace grasp::io {
namespace {

/// Farther than this from the centroid (in file units) a planned object is probably not in
/// meters.
constexpr double kMetersReach = 2.0;

/// An object is too large for a gripper when its narrowest width exceeds this times the span.
constexpr double kImpossibleWidth = 10.0;

/// The narrowest width of the mesh across the faces of its convex hull (its AABB's smallest
/// extent when the hull is flat).
double NarrowestWidth(const evaluator::ObjectModel& model) {
  const Points3& v = model.mesh.vertices;
  if (model.hull_triangles.rows() == 0) {
    return (v.colwise().maxCoeff() - v.colwise().minCoeff()).minCoeff();
  }
  double narrowest = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < model.hull_triangles.rows(); ++f) {
    const Eigen::Vector3d a = v.row(model.hull_triangles(f, 0)).transpose();
    const Eigen::Vector3d n = (v.row(model.hull_triangles(f, 1)).transpose() - a)
                                  .cross(v.row(model.hull_triangles(f, 2)).transpose() - a);
    if (!(n.norm() > 0.0)) continue;
    const Eigen::VectorXd heights = v * (n / n.norm());
    narrowest = std::min(narrowest, heights.maxCoeff() - heights.minCoeff());
  }
  return narrowest;
}

}  // namespace

const char* ToString(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kAuto:
      return "auto";
    case LengthUnit::kMeters:
      return "m";
    case LengthUnit::kCentimeters:
      return "cm";
    case LengthUnit::kMillimeters:
      return "mm";
  }
  return "unknown";
}

double UnitsPerMeter(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kCentimeters:
      return 100.0;
    case LengthUnit::kMillimeters:
      return 1000.0;
    default:
      return 1.0;
  }
}

LoadedObject LoadObject(const std::string& path, const ObjectLoadParams& params) {
  CheckInputFile(path, "mesh file");
  return MakeObject(geometry::LoadMesh(path), path, params);
}

LoadedObject MakeObject(geometry::LoadedMesh loaded, const std::string& path,
                        const ObjectLoadParams& params) {
  if (const double per_meter = UnitsPerMeter(params.units); per_meter != 1.0) {
    loaded.mesh.vertices /= per_meter;
  }
  LoadedObject object;
  object.path = path;
  object.units = params.units;
  object.report = loaded.report;
  object.model = evaluator::BuildObjectModel(std::move(loaded.mesh), path);
  const geometry::MeshLoadReport& report = object.report;
  if (report.inverted_components > 0) {
    object.warnings.push_back("mesh '" + path + "': inward-facing triangles flipped (" +
                              std::to_string(report.inverted_components) +
                              " closed piece(s) wound inward, turned outward)");
  } else if (report.flipped_triangles > 0) {
    object.warnings.push_back("mesh '" + path + "': " + std::to_string(report.flipped_triangles) +
                              " triangles reoriented to match their neighbours");
  }
  if (report.conflicting_triangles > 0) {
    object.warnings.push_back(
        "mesh '" + path + "': " + std::to_string(report.conflicting_triangles) +
        " triangles cannot be oriented consistently (a non-orientable surface); its normals and "
        "centroid are unreliable");
  }
  const std::string topology = geometry::TopologyWarning(object.model.topology);
  if (!topology.empty()) object.warnings.push_back("mesh '" + path + "': " + topology);
  if (params.meters) {
    const std::string warning = MetersWarning(object);
    if (!warning.empty()) object.warnings.push_back(warning);
  }
  return object;
}

std::string MetersWarning(const LoadedObject& object) {
  if (object.units != LengthUnit::kAuto || !(object.model.r_max > kMetersReach)) return "";
  std::ostringstream reach;
  reach << std::setprecision(3) << object.model.r_max;
  return "mesh '" + object.path + "' reaches " + reach.str() +
         " units from its centroid: lengths are taken as meters (is it in millimetres?)";
}

Json MeshToJson(const LoadedObject& object) {
  const evaluator::ObjectModel& model = object.model;
  const geometry::MeshLoadReport& report = object.report;
  Json mesh;
  mesh["path"] = object.path;
  mesh["units"] = ToString(object.units);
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
  mesh["flipped_triangles"] = report.flipped_triangles;
  mesh["inverted_components"] = report.inverted_components;
  mesh["conflicting_triangles"] = report.conflicting_triangles;
  mesh["area"] = Number(model.mass.area);
  mesh["volume"] = Number(model.mass.volume);
  mesh["centroid"] = Vector(model.p_OR);
  mesh["centroid_kind"] = model.mass.volume_centroid ? "volume" : "area";
  mesh["r_max"] = Number(model.r_max);
  mesh["hull_vertices"] = static_cast<int>(model.hull_vertices.size());
  return mesh;
}

void CheckObjectUnits(const LoadedObject& object, const planner::Gripper& gripper) {
  if (object.units != LengthUnit::kAuto) return;
  const double span = planner::MaxSpan(gripper);
  const double narrowest = NarrowestWidth(object.model);
  if (!(span > 0.0) || narrowest <= kImpossibleWidth * span) return;
  // the unit that brings it nearest the gripper's span
  const char* likely =
      std::abs(std::log(narrowest / 100.0 / span)) < std::abs(std::log(narrowest / 1000.0 / span))
          ? "cm"
          : "mm";
  std::ostringstream width;
  width << std::setprecision(3) << narrowest;
  throw InputError("mesh '" + object.path + "' is " + width.str() +
                   " units across at its narrowest, but gripper '" + gripper.name() + "' spans " +
                   FormatNumber(span) + " m: is it in " +
                   (std::string(likely) == "mm" ? "millimetres" : "centimetres") +
                   "? Give --units " + likely + " (or --units m to plan it as it is)");
}

}  // namespace grasp::io
