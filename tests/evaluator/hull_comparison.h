#pragma once
/// @file
/// Plane-for-plane comparison of two wrench hulls (the structured walk against Qhull's path).

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "evaluator/wrench_hull.h"

namespace grasp::testing {

/// Normals and offsets of two hulls agree to this (the plane-for-plane criterion).
constexpr double kHullPlaneTol = 1e-9;

/// "" when the hulls have the same hyperplanes (the same count, each normal and offset of one
/// within kHullPlaneTol of exactly one of the other) and the same dual graph under that
/// matching; else the first difference.
inline std::string CompareHulls(const evaluator::WrenchHull& a, const evaluator::WrenchHull& b) {
  std::ostringstream out;
  const int h = a.num_hyperplanes();
  if (b.num_hyperplanes() != h) {
    out << "counts differ: " << h << " vs " << b.num_hyperplanes();
    return out.str();
  }
  // b's planes by their first normal coordinate; match each of a's within the tolerance
  std::vector<int> order(h);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int i, int j) { return b.normals(i, 0) < b.normals(j, 0); });
  std::vector<double> keys(h);
  for (int i = 0; i < h; ++i) keys[i] = b.normals(order[i], 0);
  std::vector<int> match(h, -1), matched_by(h, -1);
  for (int k = 0; k < h; ++k) {
    const double key = a.normals(k, 0);
    for (auto it = std::lower_bound(keys.begin(), keys.end(), key - kHullPlaneTol);
         it != keys.end() && *it <= key + kHullPlaneTol; ++it) {
      const int j = order[it - keys.begin()];
      if ((a.normals.row(k) - b.normals.row(j)).cwiseAbs().maxCoeff() <= kHullPlaneTol &&
          std::abs(a.offsets(k) - b.offsets(j)) <= kHullPlaneTol) {
        match[k] = j;
        break;
      }
    }
    if (match[k] < 0) {
      out << "plane " << k << " (offset " << a.offsets(k) << ") has no match";
      return out.str();
    }
    if (matched_by[match[k]] >= 0) {
      out << "planes " << matched_by[match[k]] << " and " << k << " match the same plane";
      return out.str();
    }
    matched_by[match[k]] = k;
  }
  // the dual graphs under the matching
  if (static_cast<int>(a.neighbors.size()) != h || static_cast<int>(b.neighbors.size()) != h) {
    return "neighbour lists missing";
  }
  for (int k = 0; k < h; ++k) {
    std::vector<int> mapped;
    for (int j : a.neighbors[k]) mapped.push_back(match[j]);
    std::sort(mapped.begin(), mapped.end());
    if (mapped != b.neighbors[match[k]]) {
      out << "plane " << k << ": neighbours differ (" << a.neighbors[k].size() << " vs "
          << b.neighbors[match[k]].size() << ")";
      return out.str();
    }
  }
  return "";
}

}  // namespace grasp::testing
