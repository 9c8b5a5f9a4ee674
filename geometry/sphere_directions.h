#pragma once
/// @file
/// Sets of unit directions on the sphere, with quadrature weights and a triangulation.

#include <Eigen/Core>

#include "geometry/types.h"

namespace grasp::geometry {

/// Unit directions with solid-angle weights (summing to 4 pi) and a triangulation of the
/// sphere over them (outward-oriented), so that values per direction form a closed mesh.
struct DirectionSet {
  Points3 directions;       ///< D x 3 unit vectors
  Eigen::VectorXd weights;  ///< D solid angles (steradians), summing to 4 pi
  Triangles triangles;      ///< triangulation of the sphere, indices into `directions`
  int size() const { return static_cast<int>(directions.rows()); }
};

/// The paper's spherical grid at `step_deg`: polar angle theta = step, 2 step, ... < 180 and
/// azimuth phi = 0, step, ... < 360, plus the two poles once each. 10 degrees gives
/// 17 x 36 + 2 = 614 directions, ordered +z pole, rings by increasing theta (each by
/// increasing phi), -z pole. A ring direction weighs its share of the band theta +- step / 2,
/// a pole the cap of half-angle step / 2.
/// @pre 0 < step_deg <= 90 and 180 / step_deg is an integer (within 1e-9).
/// @throws std::invalid_argument otherwise.
DirectionSet SphericalGrid(double step_deg);

/// Vertices of a geodesic dome: an icosahedron subdivided `level` times (each triangle into 4)
/// and projected to the sphere: 10 * 4^level + 2 directions (level 0: 12, 2: 162, 4: 2562).
/// A direction weighs a third of the solid angle of its incident spherical triangles.
/// @pre 0 <= level <= 8. @throws std::invalid_argument otherwise.
DirectionSet GeodesicDome(int level);

/// A direction set by name: the spherical grid at a step, or a geodesic dome at a level.
struct DirectionSpec {
  enum class Kind { kGrid, kGeodesic };
  Kind kind = Kind::kGrid;
  double step_deg = 10.0;  ///< kGrid: the grid step, degrees
  int level = 0;           ///< kGeodesic: subdivisions of the icosahedron
};

/// Most directions of a set (geodesic:8 has 655,362; each direction costs a few hundred bytes in
/// an evaluation and its output).
constexpr int kMaxDirections = 700000;

/// The number of directions the spec gives (without building them); 0 for an invalid spec.
long long DirectionCount(const DirectionSpec& spec);

/// @throws std::invalid_argument unless the grid step lies in (0, 90] and divides 180 (within
///         1e-9), or the geodesic level in [0, 8], and the set has at most kMaxDirections.
void ValidateDirectionSpec(const DirectionSpec& spec);

/// SphericalGrid(spec.step_deg) or GeodesicDome(spec.level).
/// @throws std::invalid_argument as ValidateDirectionSpec.
DirectionSet BuildDirectionSet(const DirectionSpec& spec);

}  // namespace grasp::geometry
