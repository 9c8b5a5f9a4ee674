#include "geometry/mesh_cleaning.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <array>
#include <vector>

#include "geometry/mesh_orientation.h"

namespace grasp::geometry::internal {
namespace {

/// Relative merge distance used when MeshLoadParams::merge_distance <= 0.
constexpr double kRelativeMergeDistance = 1e-9;

/// Merges positions closer than `tolerance` (greedy, in input order, on a hash grid of cell
/// size >= tolerance). Returns the representative index of every position, the representatives
/// being the first position of each cluster.
std::vector<int> MergeByPosition(const std::vector<Eigen::Vector3d>& positions, double tolerance,
                                 double diagonal, const Eigen::Vector3d& lower) {
  const int n = static_cast<int>(positions.size());
  std::vector<int> representative(n);
  // a cell never smaller than the floating-point resolution keeps the cell indices in range
  const double cell = std::max({tolerance, diagonal * 1e-15, 1e-300});
  using Key = std::array<std::int64_t, 3>;
  const auto hash = [](const Key& key) {
    std::uint64_t h = 0;
    for (std::int64_t k : key) {
      h ^= std::hash<std::int64_t>()(k) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return h * 0x9e3779b97f4a7c15ULL;  // spread the low bits the mask keeps
  };
  // open addressing, linear probing: each occupied slot is a cell and the first representative
  // in it; later ones follow in `next`, in input order
  std::size_t slots = 16;
  while (slots < 2 * static_cast<std::size_t>(n)) slots *= 2;
  const std::size_t mask = slots - 1;
  std::vector<Key> slot_key(slots);
  std::vector<int> slot_first(slots, -1), slot_last(slots, -1), next(n, -1);
  const auto find = [&](const Key& key) {
    std::size_t s = hash(key) & mask;
    while (slot_first[s] >= 0 && slot_key[s] != key) s = (s + 1) & mask;
    return s;
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = (positions[i] - lower) / cell;
    const Key key = {static_cast<std::int64_t>(std::floor(q.x())),
                     static_cast<std::int64_t>(std::floor(q.y())),
                     static_cast<std::int64_t>(std::floor(q.z()))};
    // look for an earlier representative in the 27 neighbouring cells
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const std::size_t s = find({key[0] + dx, key[1] + dy, key[2] + dz});
          for (int r = slot_first[s]; r >= 0; r = next[r]) {
            if ((positions[r] - positions[i]).norm() <= tolerance) {
              found = r;
              break;
            }
          }
        }
      }
    }
    if (found >= 0) {
      representative[i] = found;
      continue;
    }
    representative[i] = i;
    const std::size_t s = find(key);
    if (slot_first[s] < 0) {
      slot_key[s] = key;
      slot_first[s] = i;
    } else {
      next[slot_last[s]] = i;
    }
    slot_last[s] = i;
  }
  return representative;
}

}  // namespace

void CleanRawMesh(const RawMesh& raw, const std::string& path, const MeshLoadParams& params,
                  LoadedMesh* loaded) {
  LoadedMesh& result = *loaded;
  MeshLoadReport& report = result.report;

  // every vertex of a triangle must be finite
  std::vector<char> referenced(raw.positions.size(), 0);
  for (const auto& t : raw.triangles) {
    for (int k : t) referenced[k] = 1;
  }
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    if (referenced[i] && !raw.positions[i].allFinite()) {
      throw MeshError(path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
    if (referenced[i] && raw.positions[i].cwiseAbs().maxCoeff() > kMaxMeshCoordinate) {
      std::ostringstream value;
      value << raw.positions[i].cwiseAbs().maxCoeff();
      throw MeshError(path + ": vertex " + std::to_string(i) + " has a coordinate of magnitude " +
                      value.str() + ", beyond 1e9 (areas and volumes would overflow)");
    }
  }

  // bounding box of the finite positions sets the default merge distance
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    if (!raw.positions[i].allFinite()) continue;
    lower = lower.cwiseMin(raw.positions[i]);
    upper = upper.cwiseMax(raw.positions[i]);
  }
  const double diagonal = (upper - lower).norm();
  const double tolerance =
      params.merge_distance > 0.0 ? params.merge_distance : kRelativeMergeDistance * diagonal;

  // merge by position; non-finite positions are unreferenced and merged with nothing
  std::vector<Eigen::Vector3d> finite = raw.positions;
  for (auto& p : finite) {
    if (!p.allFinite()) p = lower;
  }
  std::vector<int> representative = MergeByPosition(finite, tolerance, diagonal, lower);
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    if (!raw.positions[i].allFinite()) representative[i] = static_cast<int>(i);
  }
  int distinct = 0;
  for (std::size_t i = 0; i < representative.size(); ++i) {
    if (representative[i] == static_cast<int>(i)) ++distinct;
  }
  report.merged_vertices = std::max(0, report.input_vertices - distinct);

  // drop triangles that became degenerate: repeated indices or a zero cross product
  std::vector<std::array<int, 3>> kept;
  kept.reserve(raw.triangles.size());
  for (const auto& t : raw.triangles) {
    const std::array<int, 3> m = {representative[t[0]], representative[t[1]], representative[t[2]]};
    if (m[0] == m[1] || m[1] == m[2] || m[2] == m[0]) {
      ++report.dropped_degenerate;
      continue;
    }
    const Eigen::Vector3d cross = (raw.positions[m[1]] - raw.positions[m[0]])
                                      .cross(raw.positions[m[2]] - raw.positions[m[0]]);
    if (cross.squaredNorm() == 0.0) {
      ++report.dropped_degenerate;
      continue;
    }
    kept.push_back(m);
  }
  if (kept.empty()) {
    throw MeshError(path + ": no triangles (all " + std::to_string(raw.triangles.size()) +
                    " triangles have zero area)");
  }

  // keep the referenced representatives, in input order
  std::vector<char> used(raw.positions.size(), 0);
  for (const auto& t : kept) {
    for (int k : t) used[k] = 1;
  }
  std::vector<int> new_index(raw.positions.size(), -1);
  int count = 0;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (used[i]) new_index[i] = count++;
  }
  report.unused_vertices = distinct - count;

  TriangleMesh& mesh = result.mesh;
  mesh.vertices.resize(count, 3);
  for (std::size_t i = 0; i < new_index.size(); ++i) {
    if (new_index[i] >= 0) mesh.vertices.row(new_index[i]) = raw.positions[i].transpose();
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f) {
    for (int k = 0; k < 3; ++k) mesh.triangles(f, k) = new_index[kept[f][k]];
  }

  // consistent, outward windings
  if (params.orient_outward) {
    const OrientationReport orientation = OrientOutward(&mesh);
    report.flipped_triangles = orientation.flipped_triangles;
    report.inverted_components = orientation.inverted_components;
    report.conflicting_triangles = orientation.conflicting_triangles;
  }
}

}  // namespace grasp::geometry::internal
