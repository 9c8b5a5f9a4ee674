#pragma once
/// @file
/// The undirected edges of a triangle mesh, with the triangle corners that use each: what
/// orientation, topology and adjacency need, built by one sort instead of a map per edge.

#include <vector>

#include "geometry/types.h"

namespace grasp::geometry {

/// Corner c = 3 f + k of triangle f uses the edge from its corner k to corner k + 1 (mod 3).
/// An edge whose two ends are the same vertex is no edge.
struct MeshEdges {
  /// The corners, grouped by undirected edge: edges in increasing (lower vertex, higher
  /// vertex) order, the corners of one edge in increasing order.
  std::vector<int> corners;
  /// Edge e's corners are corners[starts[e]] .. corners[starts[e + 1] - 1].
  std::vector<int> starts;
  /// Per corner 3 f + k, its edge; -1 when both ends are one vertex.
  std::vector<int> edge_of;

  int num_edges() const { return starts.empty() ? 0 : static_cast<int>(starts.size()) - 1; }
  /// How many corners use edge e.
  int uses(int e) const { return starts[e + 1] - starts[e]; }
};

/// The edges of `triangles` (indices are not checked against a vertex count).
MeshEdges BuildMeshEdges(const Triangles& triangles);

}  // namespace grasp::geometry
