#include "io/object_loader.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "common/format.h"
#include "geometry/mesh_check.h"
#include "geometry/mesh_edges.h"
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
double NarrowestWidthOf(const evaluator::ObjectModel& model) {
  const Points3& v = model.mesh.vertices;
  const Triangles& hull = model.hull_triangles;
  const int num_hull = static_cast<int>(model.hull_vertices.size());
  if (hull.rows() == 0 || num_hull == 0 ||
      static_cast<int>(model.hull_neighbors.size()) != num_hull) {
    return (v.colwise().maxCoeff() - v.colwise().minCoeff()).minCoeff();
  }
  // The narrowest width of a convex polytope is across one of its facets: the facet's normal
  // times the farthest hull vertex. That vertex is found by climbing the hull's edges (a
  // linear function's local maximum on a polytope is global), starting from the previous
  // facet's, with the facets visited breadth first over shared edges so that it moves little.
  std::vector<int> position(v.rows(), -1);
  for (int i = 0; i < num_hull; ++i) position[model.hull_vertices[i]] = i;
  const int num_faces = static_cast<int>(hull.rows());
  // faces sharing an edge, in the order of the edges (lower vertex, higher vertex)
  const geometry::MeshEdges edges = geometry::BuildMeshEdges(hull);
  std::vector<int> first(num_faces + 1, 0), adjacent;
  const auto each_pair = [&](auto&& link) {
    for (int e = 0; e < edges.num_edges(); ++e) {
      for (int i = edges.starts[e]; i + 1 < edges.starts[e + 1]; ++i) {
        link(edges.corners[i] / 3, edges.corners[i + 1] / 3);
      }
    }
  };
  each_pair([&](int f, int g) {
    ++first[f + 1];
    ++first[g + 1];
  });
  for (int f = 0; f < num_faces; ++f) first[f + 1] += first[f];
  adjacent.resize(first[num_faces]);
  std::vector<int> filled(first.begin(), first.end() - 1);
  each_pair([&](int f, int g) {
    adjacent[filled[f]++] = g;
    adjacent[filled[g]++] = f;
  });
  double narrowest = std::numeric_limits<double>::infinity();
  std::vector<char> seen(num_faces, 0);
  std::vector<int> queue;
  queue.reserve(num_faces);
  int at = 0;  // position in hull_vertices of the current farthest vertex
  for (int start = 0; start < num_faces; ++start) {
    if (seen[start]) continue;
    seen[start] = 1;
    queue.assign(1, start);
    for (std::size_t next = 0; next < queue.size(); ++next) {
      const int f = queue[next];
      for (int i = first[f]; i < first[f + 1]; ++i) {
        const int g = adjacent[i];
        if (!seen[g]) {
          seen[g] = 1;
          queue.push_back(g);
        }
      }
      const Eigen::Vector3d a = v.row(hull(f, 0)).transpose();
      Eigen::Vector3d n =
          (v.row(hull(f, 1)).transpose() - a).cross(v.row(hull(f, 2)).transpose() - a);
      if (!(n.norm() > 0.0) || position[hull(f, 0)] < 0) continue;
      n = -n.normalized();  // inward: the farthest vertex maximises n . v
      const double base = n.dot(a);
      double height = n.dot(v.row(model.hull_vertices[at]).transpose());
      for (bool climbed = true; climbed;) {
        climbed = false;
        for (int j : model.hull_neighbors[at]) {
          const double h = n.dot(v.row(model.hull_vertices[j]).transpose());
          if (h > height) {
            height = h;
            at = j;
            climbed = true;
          }
        }
      }
      narrowest = std::min(narrowest, height - base);
    }
  }
  return narrowest;
}

}  // namespace

double NarrowestWidth(const evaluator::ObjectModel& model) { return NarrowestWidthOf(model); }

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

void CheckObjectUnits(const LoadedObject& object, const gripper::Gripper& gripper) {
  if (object.units != LengthUnit::kAuto) return;
  const double span = gripper::MaxSpan(gripper);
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
