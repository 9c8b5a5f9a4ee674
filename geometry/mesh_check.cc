#include "geometry/mesh_check.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/mesh_io.h"

namespace grasp::geometry {
namespace {

/// A closed mesh is flat when |signed volume| <= kRelativeVolume * diagonal^3.
constexpr double kRelativeVolume = 1e-12;
/// An open mesh is flat when every vertex lies within kRelativeFlatness * diagonal of a plane.
constexpr double kRelativeFlatness = 1e-9;

/// Signed volume of a mesh (divergence theorem, tetrahedra to `reference`).
double SignedVolume(const TriangleMesh& mesh, const Eigen::Vector3d& reference) {
  double six_volume = 0.0;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose() - reference;
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose() - reference;
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose() - reference;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

}  // namespace

MeshTopology AnalyzeTopology(const TriangleMesh& mesh) {
  // one entry per directed edge: (lower index, higher index, 1 if traversed upward)
  std::vector<std::tuple<int, int, int>> edges;
  edges.reserve(3 * static_cast<std::size_t>(mesh.num_triangles()));
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(f, k);
      const int b = mesh.triangles(f, (k + 1) % 3);
      // a repeated index is not an edge
      if (a == b) continue;
      edges.emplace_back(std::min(a, b), std::max(a, b), a < b ? 1 : 0);
    }
  }
  std::sort(edges.begin(), edges.end());

  // classify each run of equal undirected edges
  MeshTopology topology;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int upward = 0;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i])) {
      upward += std::get<2>(edges[j]);
      ++j;
    }
    const std::size_t uses = j - i;
    ++topology.num_edges;
    if (uses == 1) {
      ++topology.boundary_edges;
    } else if (uses >= 3) {
      ++topology.non_manifold_edges;
    } else if (upward != 1) {
      ++topology.inconsistent_edges;
    }
    i = j;
  }
  return topology;
}

void ValidateMesh(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.num_triangles() == 0) throw MeshError(name + ": no triangles");

  // indices in range
  const int num_vertices = mesh.num_vertices();
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(f, k);
      if (v < 0 || v >= num_vertices) {
        throw MeshError(name + ": triangle " + std::to_string(f) + " has vertex index " +
                        std::to_string(v) + ", out of range [0, " + std::to_string(num_vertices) +
                        ")");
      }
    }
  }

  // finite coordinates
  for (int v = 0; v < num_vertices; ++v) {
    if (!mesh.vertices.row(v).allFinite()) {
      throw MeshError(name + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }

  // extent of the vertices used by triangles
  std::vector<char> used(num_vertices, 0);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) used[mesh.triangles(f, k)] = 1;
  }
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int v = 0; v < num_vertices; ++v) {
    if (!used[v]) continue;
    const Eigen::Vector3d p = mesh.vertices.row(v).transpose();
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
    sum += p;
    ++count;
  }
  const double diagonal = (upper - lower).norm();
  const Eigen::Vector3d center = 0.5 * (lower + upper);

  // a closed mesh needs a non-zero enclosed volume
  if (AnalyzeTopology(mesh).closed()) {
    const double volume = SignedVolume(mesh, center);
    if (!(std::abs(volume) > kRelativeVolume * diagonal * diagonal * diagonal)) {
      std::ostringstream message;
      message << name << ": zero volume (closed mesh with signed volume " << volume
              << ", bounding-box diagonal " << diagonal << ")";
      throw MeshError(message.str());
    }
    return;
  }

  // an open mesh must not be flat: distance of the vertices from their best-fit plane
  const Eigen::Vector3d mean = sum / count;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int v = 0; v < num_vertices; ++v) {
    if (!used[v]) continue;
    const Eigen::Vector3d d = mesh.vertices.row(v).transpose() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0);
  double max_distance = 0.0;
  for (int v = 0; v < num_vertices; ++v) {
    if (!used[v]) continue;
    max_distance =
        std::max(max_distance, std::abs(normal.dot(mesh.vertices.row(v).transpose() - mean)));
  }
  if (!(max_distance > kRelativeFlatness * diagonal)) {
    throw MeshError(name + ": zero volume (open mesh whose vertices are all coplanar)");
  }
}

std::string TopologyWarning(const MeshTopology& topology) {
  if (topology.closed()) return "";
  const char* kind = topology.boundary_edges > 0       ? "open mesh"
                     : topology.non_manifold_edges > 0 ? "non-manifold mesh"
                                                       : "inconsistently oriented mesh";
  std::ostringstream out;
  out << kind << ": " << topology.boundary_edges << " boundary edges, "
      << topology.non_manifold_edges << " non-manifold edges";
  if (topology.inconsistent_edges > 0) {
    out << ", " << topology.inconsistent_edges << " inconsistently oriented edges";
  }
  out << (topology.watertight() ? "; the volume centroid is still used"
                                : "; centroid is the area centroid");
  if (topology.boundary_edges > 0) {
    out << "; S then counts pushes at the vertices of the surface as it is, so a missing part "
           "(a cut-off cap, a hole) can neither be pushed nor hold the object: close the mesh, "
           "or use --require-closed with grasp db build";
  }
  return out.str();
}

}  // namespace grasp::geometry
