#include "geometry/mesh_orientation.h"

#include <algorithm>
#include <array>
#include <queue>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/mesh_edges.h"

namespace grasp::geometry {
namespace {

/// Six times the signed volume of the triangles `faces` (winding `flip` applied).
double SixVolume(const TriangleMesh& mesh, const std::vector<int>& faces,
                 const std::vector<char>& flip) {
  // about the piece's first vertex, for accuracy far from the origin
  const Eigen::Vector3d o = mesh.vertices.row(mesh.triangles(faces.front(), 0)).transpose();
  double six = 0.0;
  for (int f : faces) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose() - o;
    Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose() - o;
    Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose() - o;
    if (flip[f]) std::swap(b, c);
    six += a.dot(b.cross(c));
  }
  return six;
}

}  // namespace

OrientationReport OrientOutward(TriangleMesh* mesh) {
  OrientationReport report;
  const int n = mesh->num_triangles();
  const MeshEdges edges = BuildMeshEdges(mesh->triangles);
  std::vector<char> seen(n, 0), flip(n, 0), conflict(n, 0);

  for (int start = 0; start < n; ++start) {
    if (seen[start]) continue;
    // one piece: breadth-first across manifold edges, each neighbour wound against this one
    std::vector<int> piece;
    bool closed = true;  // no boundary and no non-manifold edge: a solid of its own
    std::queue<int> queue;
    queue.push(start);
    seen[start] = 1;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop();
      piece.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int a = mesh->triangles(f, k), b = mesh->triangles(f, (k + 1) % 3);
        const int e = edges.edge_of[3 * f + k];
        if (e < 0) continue;
        if (edges.uses(e) != 2) closed = false;
        if (edges.uses(e) != 2) continue;
        const int first = edges.corners[edges.starts[e]];
        const int other = first / 3 == f ? edges.corners[edges.starts[e] + 1] : first;
        const int g = other / 3;
        const int g_direction =
            mesh->triangles(g, other % 3) < mesh->triangles(g, (other % 3 + 1) % 3) ? 1 : -1;
        const int f_direction = (a < b ? 1 : -1) * (flip[f] ? -1 : 1);
        // consistent neighbours traverse the shared edge in opposite directions
        const bool g_flip = g_direction == f_direction;
        if (!seen[g]) {
          seen[g] = 1;
          flip[g] = g_flip;
          queue.push(g);
        } else if (static_cast<bool>(flip[g]) != g_flip) {
          conflict[g] = 1;
        }
      }
    }

    // outward for a closed piece, the majority winding for an open one
    int flipped = 0;
    for (int f : piece) flipped += flip[f];
    bool invert = false;
    if (closed) {
      invert = SixVolume(*mesh, piece, flip) < 0.0;
      if (invert) ++report.inverted_components;
    } else {
      invert = 2 * flipped > static_cast<int>(piece.size());
    }
    if (invert) {
      for (int f : piece) flip[f] = !flip[f];
    }
  }

  // a mesh whose pieces meet along non-manifold edges (as in several scans) may still bound a
  // volume: turn it outward as a whole
  if (n > 0) {
    std::vector<int> all(n);
    for (int f = 0; f < n; ++f) all[f] = f;
    bool boundary = false;
    for (int e = 0; e < edges.num_edges(); ++e) boundary = boundary || edges.uses(e) == 1;
    if (!boundary && SixVolume(*mesh, all, flip) < 0.0) {
      for (int f = 0; f < n; ++f) flip[f] = !flip[f];
      ++report.inverted_components;
    }
  }

  // apply the windings
  for (int f = 0; f < n; ++f) {
    report.conflicting_triangles += conflict[f];
    if (!flip[f]) continue;
    ++report.flipped_triangles;
    const int b = mesh->triangles(f, 1);
    mesh->triangles(f, 1) = mesh->triangles(f, 2);
    mesh->triangles(f, 2) = b;
  }
  return report;
}

}  // namespace grasp::geometry
