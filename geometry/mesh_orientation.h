#pragma once
/// @file
/// Consistent, outward orientation of a mesh's triangles: scanned models often come wound
/// inward, or with some triangles turned against their neighbours.

#include "geometry/mesh.h"

namespace grasp::geometry {

/// What OrientOutward did.
struct OrientationReport {
  int flipped_triangles = 0;  ///< triangles whose winding was reversed
  /// Closed pieces that were wound inward (negative signed volume) and turned inside out.
  int inverted_components = 0;
  /// Triangles that could not be oriented consistently with all their neighbours (a
  /// non-orientable piece, such as a Moebius strip); 0 when every piece is orientable.
  int conflicting_triangles = 0;
};

/// Orients every edge-connected piece of the mesh consistently, by propagation across edges
/// shared by exactly two triangles (non-manifold edges are not crossed), starting from the
/// piece's first triangle. A piece that is a solid of its own (every edge in two of its
/// triangles) then faces outward (positive signed volume); another keeps the winding most of
/// its triangles had. Last, a mesh without boundary edges whose pieces together enclose a
/// negative volume (pieces meeting along non-manifold edges, as in several scans) is turned
/// inside out as a whole. Vertices are not moved.
OrientationReport OrientOutward(TriangleMesh* mesh);

}  // namespace grasp::geometry
