#include "evaluator/score_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "evaluator/force_closure.h"

namespace grasp::evaluator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The 26 cube directions, turned off the axes.
std::vector<Eigen::Vector3d> ProbeDirections() {
  const Eigen::Matrix3d R_turn =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> directions;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        directions.push_back(R_turn * Eigen::Vector3d(x, y, z).normalized());
      }
    }
  }
  return directions;
}

/// Fixed unit directions of 6-D for the epsilon bound beyond the axes (no two alike).
Eigen::Matrix<double, 20, 6> EpsilonDirections() {
  Eigen::Matrix<double, 20, 6> a;
  for (int k = 0; k < 20; ++k) {
    for (int j = 0; j < 6; ++j) a(k, j) = std::sin(1.7 * (k + 1) + 2.9 * (j + 1) * (k + 3));
    a.row(k).normalize();
  }
  return a;
}

}  // namespace

namespace {

/// Appends the rays d = [-u ; u x p] of the `keep` points eligible for u with the largest
/// torque arms |u x p|; returns how many.
int AppendRays(const DisturbanceSet& set, const Eigen::Vector3d& u, int keep,
               std::vector<Vector6d>* rays) {
  std::vector<std::pair<double, int>> arms;
  // the arm |u x p| is convex in p: with every point eligible its largest values are at hull
  // vertices
  const bool hull_only = set.unrestricted && !set.hull.empty();
  const int count = hull_only ? static_cast<int>(set.hull.size()) : set.size();
  for (int k = 0; k < count; ++k) {
    const int i = hull_only ? set.hull[k] : k;
    if (!set.Eligible(i, u)) continue;
    arms.emplace_back(-u.cross(set.p_RV.row(i).transpose()).norm(), i);
  }
  const int kept = std::min(keep, static_cast<int>(arms.size()));
  std::partial_sort(arms.begin(), arms.begin() + kept, arms.end());
  for (int k = 0; k < kept; ++k) {
    Vector6d d;
    d.head<3>() = -u;
    d.tail<3>() = u.cross(set.p_RV.row(arms[k].second).transpose());
    rays->push_back(d);
  }
  return kept;
}

/// Appends rays d = [-u ; u x p] for the points eligible for u that are farthest along
/// `around` directions v perpendicular to u (the worst point of hyperplane k maximises
/// p . (t_k x u), a direction perpendicular to u), each point once; returns how many.
int AppendExtremeRays(const DisturbanceSet& set, const Eigen::Vector3d& u, int around,
                      std::vector<Vector6d>* rays) {
  const std::vector<int> points = ExtremeEligiblePoints(set, u, around);
  for (const int i : points) {
    Vector6d d;
    d.head<3>() = -u;
    d.tail<3>() = u.cross(set.p_RV.row(i).transpose());
    rays->push_back(d);
  }
  return static_cast<int>(points.size());
}

RadiusProbes ProbesOf(const std::vector<Vector6d>& rays, const DisturbanceSet& set) {
  RadiusProbes probes;
  probes.rays.resize(static_cast<Eigen::Index>(rays.size()), 6);
  for (size_t r = 0; r < rays.size(); ++r) probes.rays.row(static_cast<Eigen::Index>(r)) = rays[r];
  probes.torque_scale = set.r_max > 0.0 ? 1.0 / set.r_max : 1.0;
  return probes;
}

/// P + w_RO in the probes' coordinates [f ; torque_scale tau], and per ray the first bound
/// on t: a . (t d) <= h(a) for a = d and a = M^-1 d (M the second moment of the points).
Eigen::VectorXd FirstBounds(const RadiusProbes& probes, const Eigen::Ref<const Wrenches>& wrenches,
                            const Vector6d& w_RO, Wrenches* points) {
  const double s = probes.torque_scale;
  *points = wrenches;
  points->rowwise() += w_RO.transpose();
  points->rightCols<3>() *= s;
  // the rays' exit normals if P + w_RO were the ellipsoid of its second moment: M^-1 d
  Eigen::Matrix<double, 6, 6> moment = points->transpose() * *points;
  moment.diagonal().array() += 1e-12 * moment.trace();
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(moment);
  const bool shaped = llt.info() == Eigen::Success;
  Eigen::VectorXd bounds(probes.size());
  for (int r = 0; r < probes.size(); ++r) {
    Vector6d d = probes.rays.row(r).transpose();
    d.tail<3>() *= s;
    double t = kInf;
    for (int k = 0; k < (shaped ? 2 : 1); ++k) {
      const Vector6d a = k == 0 ? d : Vector6d(llt.solve(d));
      const double ad = a.dot(d);
      if (ad > 0.0) t = std::min(t, (*points * a).maxCoeff() / ad);
    }
    bounds(r) = t;
  }
  return bounds;
}

/// A bound t on the ray t d (d in the points' coordinates) lowered by `steps` cuts: the plane
/// through the nearest point of P to t d, normal to the gap, cuts the ray closer (a valid
/// plane whether or not Wolfe's iteration converged).
double RefineRay(const Wrenches& points, const Vector6d& d, double t, int steps) {
  Wrenches relative(points.rows(), 6);
  for (int step = 0; step < steps && std::isfinite(t) && t > 0.0; ++step) {
    relative = points;
    relative.rowwise() -= (t * d).transpose();
    if (!relative.allFinite()) break;  // the nearest-point query refuses non-finite points
    const NearestPointResult nearest = ComputeNearestPointToOrigin(relative);
    const Vector6d gap = -nearest.point;  // from P towards t d
    const double ad = gap.dot(d);
    const double margin = (relative * nearest.point).minCoeff();  // every point: >= margin
    if (!(margin > 0.0) || !(ad > 0.0)) break;  // t d is (nearly) in P: t is tight
    t -= margin / ad;
  }
  return t;
}

}  // namespace

RadiusProbes BuildRadiusProbes(const DisturbanceSet& set, const RadiusProbeParams& params) {
  const int keep = std::max(1, params.points_per_direction);
  std::vector<Vector6d> rays;
  for (const Eigen::Vector3d& u : ProbeDirections()) AppendRays(set, u, keep, &rays);
  return ProbesOf(rays, set);
}

VolumeProbes BuildVolumeProbes(const DisturbanceSet& set, const geometry::DirectionSet& directions,
                               const RadiusProbeParams& params) {
  VolumeProbes out;
  if (set.unrestricted) return out;  // ranked by the exact volume: no bound here
  const int around = std::max(1, params.points_around);
  std::vector<Vector6d> rays;
  out.direction_rays.assign(1, 0);
  out.weights = directions.weights;
  out.closed = true;
  for (Eigen::Index d = 0; d < directions.directions.rows(); ++d) {
    const int kept =
        AppendExtremeRays(set, directions.directions.row(d).transpose(), around, &rays);
    if (kept == 0) out.closed = false;  // S is open along it: every volume is 0
    out.direction_rays.push_back(static_cast<int>(rays.size()));
  }
  out.probes = ProbesOf(rays, set);
  return out;
}

double MinRadiusUpperBound(const RadiusProbes& probes, const Eigen::Ref<const Wrenches>& wrenches,
                           const Vector6d& w_RO, const RadiusBoundParams& params) {
  const int n = static_cast<int>(wrenches.rows());
  if (n == 0 || probes.size() == 0) return n == 0 ? 0.0 : kInf;
  // P + w_RO in coordinates [f ; torque_scale tau] (any linear map keeps the bound valid; this
  // one balances the nearest-point metric)
  const double s = probes.torque_scale;
  Wrenches points;
  const Eigen::VectorXd first = FirstBounds(probes, wrenches, w_RO, &points);
  std::vector<std::pair<double, int>> bounds;
  bounds.reserve(probes.size());
  for (int r = 0; r < probes.size(); ++r) bounds.emplace_back(first(r), r);
  double bound = kInf;
  for (const auto& b : bounds) bound = std::min(bound, b.first);
  const int refined = std::clamp(params.refined_probes, 0, static_cast<int>(bounds.size()));
  std::partial_sort(bounds.begin(), bounds.begin() + refined, bounds.end());
  // the smallest few moved onto P
  for (int k = 0; k < refined; ++k) {
    Vector6d d = probes.rays.row(bounds[k].second).transpose();
    d.tail<3>() *= s;
    bound = std::min(bound, RefineRay(points, d, bounds[k].first, params.refine_steps));
  }
  return std::max(bound, 0.0);
}

double VolumeUpperBound(const VolumeProbes& volume, const Eigen::Ref<const Wrenches>& wrenches,
                        const Vector6d& w_RO, const RadiusBoundParams& params) {
  if (volume.direction_rays.size() < 2) return kInf;
  if (!volume.closed || wrenches.rows() == 0) return 0.0;
  Wrenches points;
  const Eigen::VectorXd first = FirstBounds(volume.probes, wrenches, w_RO, &points);
  const int num_directions = static_cast<int>(volume.direction_rays.size()) - 1;
  // per direction the smallest bound of its rays, and that ray
  std::vector<double> t(num_directions, kInf);
  std::vector<int> ray(num_directions, -1);
  for (int d = 0; d < num_directions; ++d) {
    for (int r = volume.direction_rays[d]; r < volume.direction_rays[d + 1]; ++r) {
      if (first(r) < t[d]) {
        t[d] = first(r);
        ray[d] = r;
      }
    }
  }
  // the directions that contribute most, refined
  std::vector<std::pair<double, int>> contributions(num_directions);
  for (int d = 0; d < num_directions; ++d) {
    const double td = std::max(t[d], 0.0);
    contributions[d] = {-volume.weights(d) * td * td * td, d};
  }
  const int refined = std::clamp(params.refined_probes, 0, num_directions);
  std::partial_sort(contributions.begin(), contributions.begin() + refined, contributions.end());
  for (int k = 0; k < refined; ++k) {
    const int d = contributions[k].second;
    if (ray[d] < 0) continue;
    Vector6d direction = volume.probes.rays.row(ray[d]).transpose();
    direction.tail<3>() *= volume.probes.torque_scale;
    t[d] = RefineRay(points, direction, t[d], params.refine_steps);
  }
  double sum = 0.0;
  for (int d = 0; d < num_directions; ++d) {
    const double td = std::max(t[d], 0.0);
    sum += volume.weights(d) * td * td * td;
  }
  return sum / 3.0;
}

double EpsilonUpperBound(const Eigen::Ref<const Wrenches>& wrenches, double torque_scale) {
  static const Eigen::Matrix<double, 20, 6> kOthers = EpsilonDirections();
  Wrenches scaled = wrenches;
  scaled.rightCols<3>() *= torque_scale;
  double bound = kInf;
  // +-e_j: the largest and the negated smallest coordinate
  for (int j = 0; j < 6; ++j) {
    bound = std::min(bound, scaled.col(j).maxCoeff());
    bound = std::min(bound, -scaled.col(j).minCoeff());
  }
  const Eigen::MatrixXd support = scaled * kOthers.transpose();
  for (int k = 0; k < kOthers.rows(); ++k) bound = std::min(bound, support.col(k).maxCoeff());
  // +- the principal axes of the second moment: P is thinnest along the smallest
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> axes(scaled.transpose() *
                                                                        scaled);
  if (axes.info() == Eigen::Success) {
    const Eigen::MatrixXd along = scaled * axes.eigenvectors();
    for (int k = 0; k < 6; ++k) {
      bound = std::min(bound, along.col(k).maxCoeff());
      bound = std::min(bound, -along.col(k).minCoeff());
    }
  }
  return std::max(bound, 0.0);
}

}  // namespace grasp::evaluator
