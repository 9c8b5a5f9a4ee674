#pragma once
/// @file
/// Plane-for-plane comparison of two wrench hulls (the structured walk against Qhull's path),
/// and the planner-style pad grasps the hull tests draw.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <random>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "evaluator/contact.h"
#include "evaluator/wrench_hull.h"

namespace grasp::testing {

/// Normals and offsets of two hulls agree to this (the plane-for-plane criterion).
constexpr double kHullPlaneTol = 1e-9;

/// Whether hyperplanes k and j of `hull` share a ridge by definition: the points of
/// `scaled_points` (in the hull's scaled coordinates) on both, within the structured walk's
/// tolerance (1e-10 times the largest |coordinate|, at least 1), span a 4-D affine set.
inline bool SharesRidge(const evaluator::WrenchHull& hull, int k, int j,
                        const Wrenches& scaled_points) {
  const double tol = 1e-10 * std::max(1.0, scaled_points.cwiseAbs().maxCoeff());
  std::vector<int> on;
  for (int i = 0; i < scaled_points.rows(); ++i) {
    if (std::abs(scaled_points.row(i).dot(hull.normals.row(k)) - hull.offsets(k)) <= tol &&
        std::abs(scaled_points.row(i).dot(hull.normals.row(j)) - hull.offsets(j)) <= tol) {
      on.push_back(i);
    }
  }
  if (on.size() < 5) return false;
  Eigen::MatrixXd spans(on.size() - 1, 6);
  for (size_t i = 1; i < on.size(); ++i) {
    spans.row(i - 1) = scaled_points.row(on[i]) - scaled_points.row(on[0]);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(spans);
  const Eigen::VectorXd& sigma = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > 1e-9 * std::max(1.0, sigma(0));
  return rank >= 4;
}

/// "" when the hulls have the same hyperplanes (the same count, each normal and offset of one
/// within kHullPlaneTol of exactly one of the other) and the same dual graph under that
/// matching; else the first difference. With `scaled_points` (the hulled points in scaled
/// coordinates), b's neighbours that a lacks are accepted when they share no ridge by
/// definition (SharesRidge): Qhull's path lists such pairs of nearly degenerate facets (the
/// stress run found them sharing only a 3-face), the walk does not. A neighbour only a has
/// is always a difference.
inline std::string CompareHulls(const evaluator::WrenchHull& a, const evaluator::WrenchHull& b,
                                const Wrenches* scaled_points = nullptr) {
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
    std::vector<int> expected = b.neighbors[match[k]];
    if (scaled_points != nullptr) {
      // b's extra neighbours that are not ridges do not count
      std::vector<int> kept;
      for (int j : expected) {
        if (std::binary_search(mapped.begin(), mapped.end(), j) ||
            SharesRidge(b, match[k], j, *scaled_points)) {
          kept.push_back(j);
        }
      }
      expected = std::move(kept);
    }
    if (mapped != expected) {
      out << "plane " << k << ": neighbours differ (" << a.neighbors[k].size() << " vs "
          << expected.size() << ")";
      return out.str();
    }
  }
  return "";
}

/// A rotation drawn from rng.
inline Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  return Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng))
      .normalized()
      .toRotationMatrix();
}

/// A parallel-jaw grasp as the planner makes it (planner/antipodal_sampler.h): pads at
/// y_G = -+width/2 pushing along +-y_G, `left` and `right` point contacts at random places of
/// each 20 x 20 mm pad face, first tangent x_G. On a flat face (`tilt` 0) a pad's contacts
/// share its normal; `tilt` > 0 turns each normal by up to that many radians (a curved
/// surface). Units: metres, the gripper frame G placed at random near the origin.
inline std::vector<evaluator::Contact> PadContacts(int left, int right, double tilt,
                                                   std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Matrix3d R_OG = RandomRotation(rng);
  const Eigen::Vector3d p_OG(0.01 * unit(rng), 0.01 * unit(rng), 0.01 * unit(rng));
  const double width = 0.03 + 0.02 * unit(rng);
  std::vector<evaluator::Contact> contacts;
  for (int pad = 0; pad < 2; ++pad) {
    const double side = pad == 0 ? -1.0 : 1.0;
    for (int i = 0; i < (pad == 0 ? left : right); ++i) {
      const Eigen::Vector3d p_G(0.01 * unit(rng), side * width / 2, 0.01 * unit(rng));
      Eigen::Vector3d n_G(0.0, -side, 0.0);
      n_G += tilt * Eigen::Vector3d(unit(rng), 0.0, unit(rng));
      evaluator::Contact c;
      c.p_OC = R_OG * p_G + p_OG;
      c.n_C = R_OG * n_G.normalized();
      c.t_C = R_OG.col(0);
      contacts.push_back(c);
    }
  }
  return contacts;
}

}  // namespace grasp::testing
