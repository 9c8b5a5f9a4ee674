#pragma once
/// @file
/// Topology and validity checks of a TriangleMesh.

#include <string>

#include "geometry/mesh.h"

namespace grasp::geometry {

/// Edge topology of a mesh: a closed 2-manifold has every edge in exactly two triangles.
struct MeshTopology {
  int num_edges = 0;           ///< distinct undirected edges
  int boundary_edges = 0;      ///< edges used by one triangle
  int non_manifold_edges = 0;  ///< edges used by three or more triangles
  int inconsistent_edges = 0;  ///< two-triangle edges traversed in the same direction by both
  /// True when there are no boundary, non-manifold or inconsistently oriented edges.
  bool closed() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && inconsistent_edges == 0;
  }
  /// True when the mesh bounds a volume the divergence theorem measures: no boundary and no
  /// inconsistently oriented edges (non-manifold edges, e.g. two sheets touching along an edge as
  /// in several YCB scans, are allowed).
  bool watertight() const { return boundary_edges == 0 && inconsistent_edges == 0; }
};

/// Counts boundary, non-manifold and inconsistently oriented edges.
MeshTopology AnalyzeTopology(const TriangleMesh& mesh);

/// Checks that a mesh can be evaluated: at least one triangle, finite coordinates, indices in
/// range, and a non-zero volume (a closed mesh with |signed volume| > 0, or an open one whose
/// vertices are not all coplanar). `name` (usually the file path) starts the message.
/// @throws MeshError naming the problem.
void ValidateMesh(const TriangleMesh& mesh, const std::string& name);

/// One human-readable line warning about an open or non-manifold mesh, or "" for a closed one,
/// e.g. "open mesh: 12 boundary edges, 0 non-manifold edges; centroid is the area centroid; S
/// then counts pushes at the vertices of the surface as it is ...".
std::string TopologyWarning(const MeshTopology& topology);

}  // namespace grasp::geometry
