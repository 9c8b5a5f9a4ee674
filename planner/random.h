#pragma once
/// @file
/// Deterministic random numbers for the samplers: one engine per sampler draw, seeded from the
/// run's seed and the draw's index, so results do not depend on the thread count.

#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::planner {

/// The engine of draw `index` of a run seeded with `seed` (SplitMix64 of both).
inline std::mt19937_64 DrawEngine(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return std::mt19937_64(z ^ (z >> 31));
}

/// Uniform in [0, 1), from the top 53 bits (the same on every platform, unlike
/// std::uniform_real_distribution).
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in [lo, hi).
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

/// Standard normal (Box-Muller on Uniform01: the same on every platform, unlike
/// std::normal_distribution).
inline double Normal01(std::mt19937_64& rng) {
  const double u = 1.0 - Uniform01(rng);  // in (0, 1]
  const double v = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}

/// A unit vector uniformly distributed in the spherical cap of half-angle `angle` (radians)
/// about the unit vector `axis`.
Eigen::Vector3d SampleCap(std::mt19937_64& rng, const Eigen::Vector3d& axis, double angle);

}  // namespace grasp::planner
