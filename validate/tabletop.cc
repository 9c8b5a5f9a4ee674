#include "validate/tabletop.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "geometry/mass_properties.h"

namespace grasp::validate {
namespace {

/// SplitMix64: the same numbers on every platform (the standard distributions are not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }  ///< in [0, 1)
  int Below(int n) { return static_cast<int>(Next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

/// A rotation uniform over SO(3) (Shoemake's subgroup algorithm).
Eigen::Matrix3d RandomRotation(Random* random) {
  const double u1 = random->Uniform(), u2 = 2 * M_PI * random->Uniform(),
               u3 = 2 * M_PI * random->Uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3))
      .normalized()
      .toRotationMatrix();
}

/// A mesh's centroid and the radius of the ball about it that holds it.
struct Extent {
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();
  double radius = 0.0;
};
Extent ExtentOf(const geometry::TriangleMesh& mesh) {
  Extent e;
  e.p_OC = mesh.vertices.colwise().mean().transpose();
  e.radius = (mesh.vertices.rowwise() - e.p_OC.transpose()).rowwise().norm().maxCoeff();
  return e;
}

/// One drop: the chosen objects at random orientations above random points, each above the
/// ones before it (their bounding balls apart), then settled, and each lifted out of the table
/// by what it sank into it.
TabletopArrangement Drop(const std::vector<const geometry::TriangleMesh*>& meshes,
                         const std::vector<Extent>& extents, const TabletopParams& p,
                         const SettleParams& settle, Random* random) {
  const int n = static_cast<int>(meshes.size());
  const int most = std::min(p.max_objects, n), fewest = std::min(p.min_objects, most);
  const int count = fewest + random->Below(most - fewest + 1);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  for (int i = 0; i < count; ++i) std::swap(order[i], order[i + random->Below(n - i)]);
  TabletopArrangement out;
  out.objects.assign(order.begin(), order.begin() + count);
  SettleRequest request;
  request.params = settle;
  double height = 0.0;  // the top of the balls placed so far
  for (int index : out.objects) {
    const Extent& e = extents[index];
    const Eigen::Matrix3d R_WO = RandomRotation(random);
    const Eigen::Vector3d p_WC((random->Uniform() - 0.5) * p.area,
                               (random->Uniform() - 0.5) * p.area, height + e.radius + 0.005);
    height = p_WC.z() + e.radius;
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    X_WO.linear() = R_WO;
    X_WO.translation() = p_WC - R_WO * e.p_OC;
    request.meshes.push_back(meshes[index]);
    request.X_WO.push_back(X_WO);
  }
  const SettleResult settled = Settle(request);
  out.X_WO = settled.X_WO;
  // MuJoCo's soft contacts let a resting object sink microns into the table: lifted out
  for (std::size_t i = 0; i < out.X_WO.size(); ++i) {
    const Eigen::Matrix3d& R = out.X_WO[i].linear();
    const double lowest =
        ((meshes[out.objects[i]]->vertices * R.transpose()).col(2).array() +
         out.X_WO[i].translation().z())
            .minCoeff();
    if (lowest < 0.0) out.X_WO[i].translation().z() -= lowest;
  }
  out.sim_seconds = settled.sim_seconds;
  if (!settled.at_rest) out.attempts = 0;  // the caller retries
  return out;
}

}  // namespace

std::vector<TabletopArrangement> GenerateTabletops(
    const std::vector<const geometry::TriangleMesh*>& meshes, const TabletopParams& params,
    const SettleParams& settle) {
  ValidateFields(params);
  if (meshes.empty()) throw std::invalid_argument("no objects to arrange");
  if (params.min_objects > params.max_objects) {
    throw std::invalid_argument("min_objects " + std::to_string(params.min_objects) +
                                " is more than max_objects " +
                                std::to_string(params.max_objects));
  }
  std::vector<Extent> extents;
  for (const geometry::TriangleMesh* mesh : meshes) extents.push_back(ExtentOf(*mesh));
  std::vector<TabletopArrangement> out;
  for (int k = 0; k < params.count; ++k) {
    for (int attempt = 1;; ++attempt) {
      // arrangement k's numbers: from the seed, k and the attempt only
      Random random(params.seed * 0x100000001b3ULL ^
                    (static_cast<std::uint64_t>(k) << 8) ^ static_cast<std::uint64_t>(attempt));
      random.Next();
      TabletopArrangement a = Drop(meshes, extents, params, settle, &random);
      if (a.attempts != 0) {
        a.attempts = attempt;
        out.push_back(std::move(a));
        break;
      }
      if (attempt == kMaxDrops) {
        throw std::invalid_argument("arrangement " + std::to_string(k) + " did not come to rest in " +
                                    std::to_string(kMaxDrops) + " drops of " +
                                    std::to_string(settle.max_time) + " s");
      }
    }
  }
  return out;
}

}  // namespace grasp::validate
