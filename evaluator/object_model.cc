#include "evaluator/object_model.h"

#include <numeric>
#include <utility>

#include "geometry/convex_hull.h"

namespace grasp::evaluator {

ObjectModel BuildObjectModel(geometry::TriangleMesh mesh, const std::string& name,
                             const ObjectModelParams& params) {
  geometry::ValidateMesh(mesh, name);

  ObjectModel model;
  model.topology = geometry::AnalyzeTopology(mesh);
  model.mass = geometry::ComputeMassProperties(mesh, model.topology.watertight());
  model.p_OR = model.mass.centroid;
  model.face_normals = geometry::ComputeFaceNormals(mesh);
  model.cones = geometry::ComputeVertexCones(mesh, params.cones);
  model.r_max = geometry::ComputeMaxDistance(mesh.vertices, model.p_OR);

  // convex hull of the vertices; a flat mesh keeps every vertex and no adjacency
  if (auto hull = geometry::ComputeConvexHull(mesh.vertices)) {
    model.hull_vertices = std::move(hull->vertex_indices);
    model.hull_neighbors = std::move(hull->neighbors);
    model.hull_triangles = std::move(hull->triangles);
  } else {
    model.hull_vertices.resize(mesh.num_vertices());
    std::iota(model.hull_vertices.begin(), model.hull_vertices.end(), 0);
  }
  model.mesh = std::move(mesh);
  return model;
}

}  // namespace grasp::evaluator
