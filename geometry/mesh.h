#pragma once
/// @file
/// The triangle mesh every module works on.

#include "geometry/types.h"

namespace grasp::geometry {

/// An indexed triangle mesh in its own frame (called O once it is the grasped object).
/// Units are whatever the file used (YCB: meters). Triangles are oriented counter-clockwise
/// seen from outside when the mesh is closed and consistently oriented.
struct TriangleMesh {
  Points3 vertices;     ///< V x 3 vertex positions.
  Triangles triangles;  ///< F x 3 indices into `vertices`.

  int num_vertices() const { return static_cast<int>(vertices.rows()); }
  int num_triangles() const { return static_cast<int>(triangles.rows()); }
};

}  // namespace grasp::geometry
