#include "geometry/mesh_edges.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace grasp::geometry {

MeshEdges BuildMeshEdges(const Triangles& triangles) {
  const int num_corners = 3 * static_cast<int>(triangles.rows());
  // (lower << 32 | higher, corner), sorted: one group per undirected edge
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(static_cast<std::size_t>(num_corners));
  MeshEdges edges;
  edges.edge_of.assign(static_cast<std::size_t>(num_corners), -1);
  for (int f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k), b = triangles(f, (k + 1) % 3);
      if (a == b) continue;
      const auto lower = static_cast<std::uint32_t>(std::min(a, b));
      const auto higher = static_cast<std::uint32_t>(std::max(a, b));
      keyed.emplace_back(static_cast<std::uint64_t>(lower) << 32 | higher, 3 * f + k);
    }
  }
  std::sort(keyed.begin(), keyed.end());
  edges.corners.resize(keyed.size());
  edges.starts.reserve(keyed.size() / 2 + 1);
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      edges.starts.push_back(static_cast<int>(i));
    }
    edges.corners[i] = keyed[i].second;
    edges.edge_of[static_cast<std::size_t>(keyed[i].second)] =
        static_cast<int>(edges.starts.size()) - 1;
  }
  edges.starts.push_back(static_cast<int>(keyed.size()));
  if (keyed.empty()) edges.starts.clear();
  return edges;
}

}  // namespace grasp::geometry
