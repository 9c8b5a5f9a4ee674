#pragma once
/// @file
/// Procedural closed meshes for tests and the demo.

#include <Eigen/Core>

#include "geometry/mesh.h"

namespace grasp::geometry {

/// Axis-aligned box with the given edge lengths, centred at the origin: 8 vertices, 12 triangles.
/// @throws std::invalid_argument unless every size is positive and finite (likewise below).
TriangleMesh MakeBox(const Eigen::Vector3d& size);

/// The paper's L-shape (Fig. 8): a box of `size` (x, y, z) centred at the origin, plus an
/// identical box attached along +x at its -y end, rotated to run along +x, so that the union
/// is an L in the xy-plane. Closed, no internal faces; with the default sizes the boxes are
/// 3 x 10 x 2.
TriangleMesh MakeLShape(const Eigen::Vector3d& size = Eigen::Vector3d(3.0, 10.0, 2.0));

/// Closed cylinder about z, centred at the origin, with `segments` sides (>= 3): two rings and
/// a centre vertex on each cap.
TriangleMesh MakeCylinder(double radius, double height, int segments);

}  // namespace grasp::geometry
