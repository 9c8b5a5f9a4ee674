#include "evaluator/structured_hull.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "evaluator/contact.h"
#include "evaluator/wrench_hull.h"
#include "evaluator_fixtures.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

/// Normals and offsets of the two paths agree to this (the plane-for-plane criterion).
constexpr double kPlaneTol = 1e-9;
/// Volumes agree to this, relative.
constexpr double kVolumeRelTol = 1e-9;

/// "" when the hulls have the same hyperplanes (normals and offsets within kPlaneTol, same
/// count) and the same dual graph up to the order of the hyperplanes; else the first
/// difference.
std::string CompareHulls(const WrenchHull& a, const WrenchHull& b) {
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
    auto it = std::lower_bound(keys.begin(), keys.end(), key - kPlaneTol);
    for (; it != keys.end() && *it <= key + kPlaneTol; ++it) {
      const int j = order[it - keys.begin()];
      if ((a.normals.row(k) - b.normals.row(j)).cwiseAbs().maxCoeff() <= kPlaneTol &&
          std::abs(a.offsets(k) - b.offsets(j)) <= kPlaneTol) {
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

/// The hull of `w` by the given method.
WrenchHull Hull(const Wrenches& w, WrenchHullMethod method, double torque_scale,
                bool volume = false, int edges = 0) {
  WrenchHullParams params;
  params.method = method;
  params.torque_scale = torque_scale;
  params.compute_volume = volume;
  params.edges_per_contact = edges;
  return ComputeWrenchHull(w, params);
}

/// Random contacts on the faces of the paper's box (axis-aligned normals).
std::vector<Contact> RandomBoxContacts(int count, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d half(1.0, 1.0, 2.5);
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const int axis = static_cast<int>(rng() % 3);
    const double side = rng() % 2 ? 1.0 : -1.0;
    Eigen::Vector3d p(unit(rng) * half(0), unit(rng) * half(1), unit(rng) * half(2));
    p(axis) = side * half(axis);
    contacts.push_back({p, -side * Eigen::Vector3d::Unit(axis)});
  }
  return contacts;
}

/// Random contacts: points in a ball, random inward-ish normals (towards the centre, tilted).
std::vector<Contact> RandomBallContacts(int count, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
    const Eigen::Vector3d tilt(gauss(rng), gauss(rng), gauss(rng));
    contacts.push_back({p, (-p.normalized() + 0.5 * tilt).normalized()});
  }
  return contacts;
}

TEST_CASE("structured hull: the paper's box grasp", "[structured_hull]") {
  const Wrenches w = ComputePrimitiveWrenches(testing::PaperBoxContacts(), FrictionParams{0.3, 8},
                                              Eigen::Vector3d::Zero());
  const double scale = 1.0 / std::sqrt(8.25);
  const WrenchHull qhull = Hull(w, WrenchHullMethod::kQhull, scale, true);
  const WrenchHull walk = Hull(w, WrenchHullMethod::kStructured, scale, true);
  REQUIRE(qhull.status == WrenchHullStatus::kOk);
  INFO(walk.message);
  REQUIRE(walk.status == WrenchHullStatus::kOk);
  CHECK(walk.method == WrenchHullMethod::kStructured);
  CHECK(walk.num_hyperplanes() == 416);
  CHECK(CompareHulls(walk, qhull) == "");
  CHECK(std::abs(walk.volume - qhull.volume) <= kVolumeRelTol * qhull.volume);
}

TEST_CASE("structured hull: random grasps agree with Qhull", "[structured_hull]") {
  std::mt19937_64 rng(11);
  int compared = 0, walked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int k = 2 + trial % 7;
    const int edges = 3 + trial % 14;
    const std::vector<Contact> contacts =
        trial % 2 ? RandomBoxContacts(k, rng) : RandomBallContacts(k, rng);
    const Wrenches w = ComputePrimitiveWrenches(contacts, FrictionParams{0.4, edges},
                                                Eigen::Vector3d::Zero());
    if (w.rows() > 128) continue;
    const WrenchHull qhull = Hull(w, WrenchHullMethod::kQhull, 0.5, true);
    const WrenchHull walk = Hull(w, WrenchHullMethod::kStructured, 0.5, true, edges);
    INFO("trial " << trial << " contacts " << k << " edges " << edges << ": " << walk.message);
    if (qhull.status != WrenchHullStatus::kOk) {
      CHECK(walk.status != WrenchHullStatus::kOk);
      continue;
    }
    ++compared;
    CHECK(walk.status == WrenchHullStatus::kOk);
    if (walk.status != WrenchHullStatus::kOk) continue;
    ++walked;
    CHECK(CompareHulls(walk, qhull) == "");
    CHECK(std::abs(walk.volume - qhull.volume) <= kVolumeRelTol * qhull.volume);
  }
  CHECK(compared > 150);
  CHECK(walked == compared);
}

}  // namespace
}  // namespace grasp::evaluator

namespace grasp::evaluator {
namespace {
TEST_CASE("debug", "[.debug]") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int k = 2 + trial % 7;
    const int edges = 3 + trial % 14;
    const std::vector<Contact> contacts =
        trial % 2 ? RandomBoxContacts(k, rng) : RandomBallContacts(k, rng);
    if (trial != 13 && trial != 89 && trial != 117 && trial != 26) continue;
    const Wrenches w = ComputePrimitiveWrenches(contacts, FrictionParams{0.4, edges},
                                                Eigen::Vector3d::Zero());
    WrenchHullParams params;
    params.torque_scale = 0.5;
    params.method = WrenchHullMethod::kQhull;
    const WrenchHull qhull = ComputeWrenchHull(w, params);
    params.try_unmerged = false;
    const WrenchHull merged = ComputeWrenchHull(w, params);
    std::printf("merged run: %d planes (%d facets)\n", merged.num_hyperplanes(), merged.num_qhull_facets);
    params.method = WrenchHullMethod::kStructured;
    params.merge_tolerance = 0.0;
    const WrenchHull walk = ComputeWrenchHull(w, params);
    std::printf("trial %d qhull %d (%d facets) walk %d status %d %s\n", trial,
                qhull.num_hyperplanes(), qhull.num_qhull_facets, walk.num_hyperplanes(),
                (int)walk.status, walk.message.c_str());
    Wrenches s = w;
    s.rightCols<3>() *= 0.5;
    {
      double mind = 1e9; int mi = -1, mj = -1;
      for (int i = 0; i < walk.num_hyperplanes(); ++i) for (int j : walk.neighbors[i]) {
        const double d = (walk.normals.row(i) - walk.normals.row(j)).norm();
        if (d < mind) mind = d, mi = i, mj = j;
      }
      std::printf("  min adjacent normal distance %.3g (%d %d) offsets %.17g %.17g\n", mind, mi, mj, mi >= 0 ? walk.offsets(mi) : 0.0, mj >= 0 ? walk.offsets(mj) : 0.0);
    }
    for (int j = 0; j < qhull.num_hyperplanes(); ++j) {
      double best = 1e9;
      int bi = -1;
      for (int i = 0; i < walk.num_hyperplanes(); ++i) {
        const double d = (walk.normals.row(i) - qhull.normals.row(j)).norm() +
                         std::abs(walk.offsets(i) - qhull.offsets(j));
        if (d < best) best = d, bi = i;
      }
      if (best > 1e-9) {
        const Eigen::VectorXd gap = s * qhull.normals.row(j).transpose();
        int on = 0;
        for (int r = 0; r < gap.size(); ++r) on += std::abs(gap(r) - qhull.offsets(j)) < 1e-6;
        Eigen::MatrixXd face(on, 6);
        int fr = 0;
        for (int r = 0; r < gap.size(); ++r) {
          if (std::abs(gap(r) - qhull.offsets(j)) < 1e-6) face.row(fr++) = s.row(r);
        }
        const Eigen::MatrixXd centred = face.rowwise() - face.colwise().mean();
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
        std::printf("  qhull plane %d unmatched: nearest walk %d at %.3g, on %d, max gap %.3g, neighbors %zu sv",
                    j, bi, best, on, gap.maxCoeff() - qhull.offsets(j), qhull.neighbors[j].size());
        for (int q = 0; q < 6; ++q) std::printf(" %.2g", svd.singularValues()(q));
        std::printf("\n");
        for (int r = 0; r < gap.size(); ++r) {
          const double d = gap(r) - qhull.offsets(j);
          if (std::abs(d) < 1e-6) std::printf("    row %d: %.3g\n", r, d);
        }
      }
    }
  }
}
}  // namespace
}  // namespace grasp::evaluator
