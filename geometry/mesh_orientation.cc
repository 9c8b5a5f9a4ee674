#include "geometry/mesh_orientation.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

namespace grasp::geometry {
namespace {

/// The triangles using each undirected edge, as (triangle, +1 if it goes from the lower to the
/// higher vertex index, else -1).
using EdgeUses = std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>>;

std::uint64_t EdgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

EdgeUses CollectEdges(const TriangleMesh& mesh) {
  EdgeUses edges;
  edges.reserve(3 * static_cast<std::size_t>(mesh.num_triangles()));
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(f, k), b = mesh.triangles(f, (k + 1) % 3);
      if (a == b) continue;
      edges[EdgeKey(a, b)].push_back({f, a < b ? 1 : -1});
    }
  }
  return edges;
}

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
  const EdgeUses edges = CollectEdges(*mesh);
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
        if (a == b) continue;
        const auto& uses = edges.at(EdgeKey(a, b));
        if (uses.size() != 2) closed = false;
        if (uses.size() != 2) continue;
        const auto& [g, g_direction] = uses[0].first == f ? uses[1] : uses[0];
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
    for (const auto& [key, uses] : edges) boundary = boundary || uses.size() == 1;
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
