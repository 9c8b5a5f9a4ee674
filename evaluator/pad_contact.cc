#include "evaluator/pad_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Geometry>

#include "common/assert.h"

namespace grasp::evaluator {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A slip speed below this fraction of the twist's largest element speed counts as none.
constexpr double kStill = 1e-12;

/// Elements within this fraction of the patch's size of its farthest one along a direction
/// make its edge row (a ray grid's row: equal up to rounding).
constexpr double kEdgeRow = 1e-6;

}  // namespace

int PatchGeneratorCount(int edges) { return edges + 2 * ((edges + 1) / 2) + 2 + edges; }

Wrenches ComputePatchGenerators(const std::vector<Contact>& elements, double mu, int edges,
                                const Eigen::Vector3d& p_OR) {
  GRASP_ASSERT(!elements.empty() && edges >= 3 && mu >= 0.0);
  const std::size_t n = elements.size();
  // the patch frame: share-weighted centre and mean normal, tangents (t1, t2)
  Eigen::Vector3d p_OP = Eigen::Vector3d::Zero(), n_P = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    normals[i] = elements[i].n_C.normalized();
    p_OP += elements[i].share * elements[i].p_OC;
    n_P += elements[i].share * normals[i];
  }
  n_P = n_P.norm() > 0.0 ? n_P.normalized() : normals[0];
  Eigen::Vector3d t1, t2;
  const Eigen::Vector3d t_given = elements[0].t_C - elements[0].t_C.dot(n_P) * n_P;
  if (t_given.norm() > 1e-12 * std::max(elements[0].t_C.norm(), 1e-300)) {
    t1 = t_given.normalized();
    t2 = n_P.cross(t1);
  } else {
    ComputeContactTangents(n_P, &t1, &t2);
  }
  // the radius of gyration in the patch plane scales the spin
  double gyration = 0.0;
  for (const Contact& c : elements) {
    const Eigen::Vector3d r = c.p_OC - p_OP;
    gyration += c.share * (r - r.dot(n_P) * n_P).squaredNorm();
  }
  const double radius = std::sqrt(gyration);

  // the twists: (translation v in the patch plane, spin w about n_P through p_OP)
  std::vector<std::pair<Eigen::Vector3d, double>> twists;
  for (int j = 0; j < edges; ++j) {
    const double th = 2.0 * kPi * j / edges;
    twists.push_back({std::cos(th) * t1 + std::sin(th) * t2, 0.0});
  }
  const int half = (edges + 1) / 2;
  for (const double spin : {1.0, -1.0}) {
    for (int j = 0; j < half; ++j) {
      const double th = 2.0 * kPi * j / half;
      const double c = std::sqrt(0.5);
      twists.push_back(
          {c * (std::cos(th) * t1 + std::sin(th) * t2), radius > 0.0 ? spin * c / radius : 0.0});
    }
  }
  for (const double spin : {1.0, -1.0}) {
    twists.push_back({Eigen::Vector3d::Zero(), radius > 0.0 ? spin / radius : 0.0});
  }
  GRASP_ASSERT(static_cast<int>(twists.size()) + edges == PatchGeneratorCount(edges));

  Wrenches out(static_cast<Eigen::Index>(PatchGeneratorCount(edges)), 6);
  for (std::size_t k = 0; k < twists.size(); ++k) {
    const auto& [v, w] = twists[k];
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d r = elements[i].p_OC - p_OP;
      Eigen::Vector3d slip = v + w * n_P.cross(r);
      slip -= slip.dot(normals[i]) * normals[i];
      const double speed = slip.norm();
      const double scale = std::max(v.norm(), std::abs(w) * radius);
      const Eigen::Vector3d s =
          speed > kStill * scale ? Eigen::Vector3d(slip / speed) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d f_i = elements[i].share * (normals[i] + mu * s);
      f += f_i;
      tau += (elements[i].p_OC - p_OR).cross(f_i);
    }
    out.block<1, 3>(static_cast<Eigen::Index>(k), 0) = f.transpose();
    out.block<1, 3>(static_cast<Eigen::Index>(k), 3) = tau.transpose();
  }

  // the pressure centre shifted to the patch's edge along u (the pad tilted on the object):
  // the whole normal force on the elements farthest along u, shared as before among them; no
  // friction (mixed with the generators above, friction at most mu times each element's load)
  double size = 0.0;
  for (const Contact& c : elements) size = std::max(size, (c.p_OC - p_OP).norm());
  for (int j = 0; j < edges; ++j) {
    const double th = 2.0 * kPi * j / edges;
    const Eigen::Vector3d u = std::cos(th) * t1 + std::sin(th) * t2;
    double reach = -std::numeric_limits<double>::infinity();
    for (const Contact& c : elements) reach = std::max(reach, (c.p_OC - p_OP).dot(u));
    const auto on_edge = [&](const Contact& c) {
      return (c.p_OC - p_OP).dot(u) >= reach - kEdgeRow * size;
    };
    double total = 0.0;
    for (const Contact& c : elements) total += on_edge(c) ? c.share : 0.0;
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      if (!on_edge(elements[i])) continue;
      const Eigen::Vector3d f_i = elements[i].share / total * normals[i];
      f += f_i;
      tau += (elements[i].p_OC - p_OR).cross(f_i);
    }
    const Eigen::Index k = static_cast<Eigen::Index>(twists.size()) + j;
    out.block<1, 3>(k, 0) = f.transpose();
    out.block<1, 3>(k, 3) = tau.transpose();
  }
  return out;
}

FoundationResult SolveFoundation(const FoundationRequest& request) {
  const std::size_t n = request.gap.size();
  GRASP_ASSERT(n > 0 && request.area.size() == n && request.stiffness > 0.0 && request.load > 0.0);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return request.gap[a] < request.gap[b]; });
  // on the piece where elements order[0..j] touch: load / k = approach A_j - sum area gap
  const double target = request.load / request.stiffness;
  double sum_area = 0.0, sum_area_gap = 0.0, approach = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = order[j];
    sum_area += request.area[i];
    sum_area_gap += request.area[i] * request.gap[i];
    approach = (target + sum_area_gap) / sum_area;
    if (j + 1 == n || approach <= request.gap[order[j + 1]]) break;
  }
  FoundationResult out;
  out.approach = approach;
  out.force.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.force[i] = request.stiffness * request.area[i] * std::max(approach - request.gap[i], 0.0);
  }
  return out;
}

JawPress PressJaw(const std::array<JawPad, 2>& pads, double stiffness, double load) {
  // the axes the object may turn about: perpendicular to the closing direction
  Eigen::Vector3d e = (pads[0].e_O - pads[1].e_O).normalized();
  Eigen::Vector3d b1, b2;
  ComputeContactTangents(e, &b1, &b2);
  // the turn's centre: midway between the pads' area centroids
  Eigen::Vector3d p_OM = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (const JawPad& pad : pads) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double area = 0.0;
    for (std::size_t i = 0; i < pad.p_OC.size(); ++i) {
      centroid += pad.area[i] * pad.p_OC[i];
      area += pad.area[i];
    }
    p_OM += 0.5 * centroid / area;
  }
  for (const JawPad& pad : pads) {
    for (const Eigen::Vector3d& p : pad.p_OC) scale = std::max(scale, (p - p_OM).norm());
  }
  scale = std::max(scale, 1e-9);

  JawPress out;
  // the pads' forces and the moment across the jaw, for a tilt
  auto press = [&](const Eigen::Vector3d& tilt, std::array<std::vector<double>, 2>* force) {
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int side = 0; side < 2; ++side) {
      const JawPad& pad = pads[side];
      FoundationRequest request;
      request.stiffness = stiffness;
      request.load = load;
      request.area = pad.area;
      request.gap.resize(pad.gap.size());
      for (std::size_t i = 0; i < pad.gap.size(); ++i) {
        const Eigen::Vector3d n = pad.n_C[i].normalized();
        const double along = std::max(n.dot(pad.e_O), 0.5);
        request.gap[i] = pad.gap[i] + n.dot(tilt.cross(pad.p_OC[i] - p_OM)) / along;
      }
      (*force)[side] = SolveFoundation(request).force;
      for (std::size_t i = 0; i < pad.gap.size(); ++i) {
        moment += (pad.p_OC[i] - p_OM).cross((*force)[side][i] * pad.n_C[i].normalized());
      }
    }
    return Eigen::Vector2d(moment.dot(b1), moment.dot(b2));
  };

  // Newton's method on the tilt, halving steps that do not reduce the moment
  constexpr int kIterations = 40;
  const double tolerance = 1e-6 * load * scale;
  const double step = 1e-6;  // rad, finite-difference step
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  auto tilt_of = [&](const Eigen::Vector2d& y) { return Eigen::Vector3d(y(0) * b1 + y(1) * b2); };
  std::array<std::vector<double>, 2> force;
  Eigen::Vector2d residual = press(tilt_of(x), &force);
  for (int it = 0; it < kIterations && residual.norm() > tolerance; ++it) {
    Eigen::Matrix2d jacobian;
    std::array<std::vector<double>, 2> scratch;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d dx = x;
      dx(k) += step;
      jacobian.col(k) = (press(tilt_of(dx), &scratch) - residual) / step;
    }
    Eigen::Vector2d delta = jacobian.fullPivLu().solve(-residual);
    if (!delta.allFinite()) break;
    // a tilt beyond a radian is no small turn: stop there
    if (delta.norm() > 1.0) delta *= 1.0 / delta.norm();
    bool improved = false;
    for (int halving = 0; halving < 30 && !improved; ++halving, delta *= 0.5) {
      std::array<std::vector<double>, 2> trial_force;
      const Eigen::Vector2d trial = press(tilt_of(x + delta), &trial_force);
      if (trial.norm() < residual.norm()) {
        x += delta;
        residual = trial;
        force = std::move(trial_force);
        improved = true;
      }
    }
    if (!improved) break;
  }
  out.force = std::move(force);
  out.tilt = tilt_of(x);
  out.tilt_angle = out.tilt.norm();
  out.balanced = residual.norm() <= tolerance;
  return out;
}

}  // namespace grasp::evaluator
