#include "geometry/sphere_directions.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace grasp::geometry {
namespace {

/// 180 / step must be this close to an integer.
constexpr double kIntegerTolerance = 1e-9;

/// Scales `weights` to sum to 4 pi.
void NormalizeWeights(Eigen::VectorXd* weights) { *weights *= 4.0 * M_PI / weights->sum(); }

/// Solid angle of the spherical triangle of unit vectors a, b, c (Van Oosterom and Strackee).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double numerator = std::abs(a.dot(b.cross(c)));
  const double denominator = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2.0 * std::atan2(numerator, denominator);
}

/// The 12 vertices and 20 outward triangles of an icosahedron on the unit sphere.
void Icosahedron(std::vector<Eigen::Vector3d>* vertices, std::vector<std::array<int, 3>>* faces) {
  const double t = 0.5 * (1.0 + std::sqrt(5.0));
  *vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
               {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : *vertices) v.normalize();
  *faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // make every face counter-clockwise seen from outside
  for (auto& f : *faces) {
    const Eigen::Vector3d& a = (*vertices)[f[0]];
    const Eigen::Vector3d& b = (*vertices)[f[1]];
    const Eigen::Vector3d& c = (*vertices)[f[2]];
    if ((b - a).cross(c - a).dot(a + b + c) < 0.0) std::swap(f[1], f[2]);
  }
}

}  // namespace

DirectionSet SphericalGrid(double step_deg) {
  const double rings_real = 180.0 / step_deg;
  if (!(step_deg > 0.0 && step_deg <= 90.0) || !(rings_real <= 1e7) ||
      !(std::abs(rings_real - std::round(rings_real)) <= kIntegerTolerance) ||
      DirectionCount({DirectionSpec::Kind::kGrid, step_deg, 0}) > kMaxDirections) {
    throw std::invalid_argument(
        "SphericalGrid: step_deg must be in (0, 90], divide 180 and give "
        "at most kMaxDirections directions, got " +
        std::to_string(step_deg));
  }
  // n polar steps give n - 1 rings of 2 n azimuths between the poles
  const int n = static_cast<int>(std::round(rings_real));
  const int rings = n - 1;
  const int per_ring = 2 * n;
  const double step = M_PI / n;
  const int size = rings * per_ring + 2;
  const int north = 0, south = size - 1;
  auto ring_vertex = [&](int ring, int j) { return 1 + ring * per_ring + (j % per_ring); };

  DirectionSet set;
  set.directions.resize(size, 3);
  set.weights.resize(size);

  // poles own a cap of half-angle step / 2
  const double cap = 2.0 * M_PI * (1.0 - std::cos(0.5 * step));
  set.directions.row(north) << 0.0, 0.0, 1.0;
  set.directions.row(south) << 0.0, 0.0, -1.0;
  set.weights[north] = cap;
  set.weights[south] = cap;

  // each ring direction owns its share of the band theta +- step / 2
  for (int ring = 0; ring < rings; ++ring) {
    const double theta = (ring + 1) * step;
    const double band = 2.0 * M_PI * (std::cos(theta - 0.5 * step) - std::cos(theta + 0.5 * step));
    for (int j = 0; j < per_ring; ++j) {
      const double phi = j * step;
      const int v = ring_vertex(ring, j);
      set.directions.row(v) << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
          std::cos(theta);
      set.weights[v] = band / per_ring;
    }
  }
  NormalizeWeights(&set.weights);

  // fans to the poles and two triangles per quad, counter-clockwise seen from outside
  set.triangles.resize(2 * per_ring * rings, 3);
  int row = 0;
  for (int j = 0; j < per_ring; ++j) {
    set.triangles.row(row++) << north, ring_vertex(0, j), ring_vertex(0, j + 1);
    set.triangles.row(row++) << south, ring_vertex(rings - 1, j + 1), ring_vertex(rings - 1, j);
  }
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (int j = 0; j < per_ring; ++j) {
      const int a = ring_vertex(ring, j), b = ring_vertex(ring, j + 1);
      const int c = ring_vertex(ring + 1, j + 1), d = ring_vertex(ring + 1, j);
      set.triangles.row(row++) << a, d, c;
      set.triangles.row(row++) << a, c, b;
    }
  }
  return set;
}

DirectionSet GeodesicDome(int level) {
  if (level < 0 || level > 8) {
    throw std::invalid_argument("GeodesicDome: level must be in [0, 8], got " +
                                std::to_string(level));
  }
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  Icosahedron(&vertices, &faces);

  // split every triangle into four, sharing each edge midpoint between its two triangles
  for (int l = 0; l < level; ++l) {
    std::unordered_map<std::uint64_t, int> midpoints;
    midpoints.reserve(3 * faces.size() / 2);
    auto midpoint = [&](int a, int b) {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                static_cast<std::uint32_t>(std::max(a, b));
      const auto [it, inserted] = midpoints.emplace(key, static_cast<int>(vertices.size()));
      if (inserted) vertices.push_back((vertices[a] + vertices[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(4 * faces.size());
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]);
      const int bc = midpoint(f[1], f[2]);
      const int ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({ab, f[1], bc});
      finer.push_back({ca, bc, f[2]});
      finer.push_back({ab, bc, ca});
    }
    faces.swap(finer);
  }

  DirectionSet set;
  const int size = static_cast<int>(vertices.size());
  set.directions.resize(size, 3);
  for (int v = 0; v < size; ++v) set.directions.row(v) = vertices[v].transpose();

  // each direction owns a third of its incident spherical triangles
  set.weights = Eigen::VectorXd::Zero(size);
  set.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    const double third = SolidAngle(vertices[t[0]], vertices[t[1]], vertices[t[2]]) / 3.0;
    for (int k = 0; k < 3; ++k) {
      set.weights[t[k]] += third;
      set.triangles(f, k) = t[k];
    }
  }
  NormalizeWeights(&set.weights);
  return set;
}

long long DirectionCount(const DirectionSpec& spec) {
  if (spec.kind == DirectionSpec::Kind::kGeodesic) {
    return spec.level >= 0 && spec.level <= 8 ? 10LL * (1LL << (2 * spec.level)) + 2 : 0;
  }
  if (!(spec.step_deg > 0.0 && spec.step_deg <= 90.0)) return 0;
  // n polar steps: n - 1 rings of 2 n directions and the poles (n bounded before rounding)
  const double n = std::round(180.0 / spec.step_deg);
  if (!(n <= 1e7)) return std::numeric_limits<long long>::max();
  const long long steps = static_cast<long long>(n);
  return (steps - 1) * 2 * steps + 2;
}

void ValidateDirectionSpec(const DirectionSpec& spec) {
  if (spec.kind == DirectionSpec::Kind::kGeodesic) {
    if (spec.level < 0 || spec.level > 8) {
      throw std::invalid_argument("geodesic level must be an integer 0..8, got " +
                                  std::to_string(spec.level));
    }
    return;
  }
  const double rings = 180.0 / spec.step_deg;
  if (!(spec.step_deg > 0.0 && spec.step_deg <= 90.0) || !(rings <= 1e7) ||
      !(std::abs(rings - std::round(rings)) <= kIntegerTolerance)) {
    throw std::invalid_argument("grid step must be a number of degrees in (0, 90] dividing 180");
  }
  if (DirectionCount(spec) > kMaxDirections) {
    throw std::invalid_argument("the grid would have " + std::to_string(DirectionCount(spec)) +
                                " directions, more than " + std::to_string(kMaxDirections) +
                                " (use a coarser step)");
  }
}

DirectionSet BuildDirectionSet(const DirectionSpec& spec) {
  ValidateDirectionSpec(spec);
  if (spec.kind == DirectionSpec::Kind::kGeodesic) return GeodesicDome(spec.level);
  return SphericalGrid(spec.step_deg);
}

}  // namespace grasp::geometry
