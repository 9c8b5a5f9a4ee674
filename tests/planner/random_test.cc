#include "planner/random.h"

#include <cmath>
#include <set>

#include <catch2/catch.hpp>

#include "test_common.h"

namespace grasp::planner {
namespace {

TEST_CASE("random: a draw's engine depends only on the seed and its index") {
  std::mt19937_64 a = DrawEngine(42, 7), b = DrawEngine(42, 7);
  for (int i = 0; i < 10; ++i) CHECK(a() == b());
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed : {0ull, 1ull, 42ull}) {
    for (std::uint64_t index = 0; index < 100; ++index) firsts.insert(DrawEngine(seed, index)());
  }
  CHECK(firsts.size() == 300);  // no two streams start alike
}

TEST_CASE("random: Uniform01 lies in 0 <= u < 1 with the right mean and variance") {
  std::mt19937_64 rng = DrawEngine(3, 0);
  constexpr int kCount = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kCount; ++i) {
    const double u = Uniform01(rng);
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / kCount, variance = sum2 / kCount - mean * mean;
  // 5 standard errors: 1 / sqrt(12 n) for the mean
  CHECK(std::abs(mean - 0.5) < 5.0 / std::sqrt(12.0 * kCount));
  CHECK(std::abs(variance - 1.0 / 12.0) < 2e-3);
  std::mt19937_64 r = DrawEngine(3, 1);
  for (int i = 0; i < 1000; ++i) {
    const double x = Uniform(r, -2.0, 5.0);
    REQUIRE(x >= -2.0);
    REQUIRE(x < 5.0);
  }
}

TEST_CASE("random: SampleCap is uniform in the cap") {
  std::mt19937_64 rng = DrawEngine(11, 0);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
  const double angle = 0.6;
  constexpr int kCount = 50000;
  int inner = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < kCount; ++i) {
    const Eigen::Vector3d u = SampleCap(rng, axis, angle);
    REQUIRE(std::abs(u.norm() - 1.0) < 1e-12);
    REQUIRE(u.dot(axis) >= std::cos(angle) - 1e-12);
    // the cap of half the solid angle: cos(theta) above the mean of cos over the cap
    inner += u.dot(axis) > 0.5 * (1.0 + std::cos(angle));
    mean += u;
  }
  CHECK(std::abs(inner / static_cast<double>(kCount) - 0.5) < 0.01);
  // the mean direction is the axis (no azimuthal bias)
  CHECK((mean.normalized() - axis).norm() < 0.01);
  // the whole sphere for angle pi
  std::mt19937_64 r = DrawEngine(11, 1);
  int upper = 0;
  for (int i = 0; i < kCount; ++i) upper += SampleCap(r, axis, M_PI).dot(axis) > 0.0;
  CHECK(std::abs(upper / static_cast<double>(kCount) - 0.5) < 0.01);
}

}  // namespace
}  // namespace grasp::planner
