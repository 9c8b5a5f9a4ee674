#pragma once
/// @file
/// Normals, volume, centroid and extent of a mesh.

#include <Eigen/Core>

#include "geometry/mesh.h"

namespace grasp::geometry {

/// Unit outward normals of the triangles (F x 3); zero rows for zero-area triangles.
Points3 ComputeFaceNormals(const TriangleMesh& mesh);

/// Unit outward vertex normals (V x 3): the area-weighted average of the incident face normals.
Points3 ComputeVertexNormals(const TriangleMesh& mesh);

/// Volume, area and reference point of a mesh.
struct MassProperties {
  double area = 0.0;    ///< surface area
  double volume = 0.0;  ///< signed enclosed volume (divergence theorem; meaningful when closed)
  Eigen::Vector3d centroid;      ///< volume centroid when closed, area centroid when open
  bool volume_centroid = false;  ///< true when `centroid` is the volume centroid
};

/// Computes area, volume and the centroid: the solid's volume centroid when `closed`, the
/// area-weighted surface centroid otherwise (or when the volume is not positive).
MassProperties ComputeMassProperties(const TriangleMesh& mesh, bool closed);

/// Largest distance from `p_O` to a row of `points` (0 for no points).
double ComputeMaxDistance(const Eigen::Ref<const Points3>& points, const Eigen::Vector3d& p_O);

}  // namespace grasp::geometry
