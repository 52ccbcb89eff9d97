#pragma once

#include <cstdint>

namespace lsnav::actors::sim {

// Seeded Gaussian range noise, fast enough for 360 draws per scan. Each draw picks one of
// 65,536 equally likely quantiles of N(0, sigma^2) with a xorshift generator: about 1 ns
// a draw, against ~15 ns for std::normal_distribution, whose cost was half of a scan's.
// The discretisation (steps of ~1e-4 sigma near the centre, tails cut at ~4.3 sigma) is
// far below anything a scan matcher can see.
class RangeNoise {
 public:
  /// metres
  RangeNoise(double sigma, uint64_t seed);
  void Reseed(uint64_t seed);
  float Draw() { return sigma_ * DrawStandard(); }
  // A draw from N(0, 1), for noise whose sigma varies per sample.
  float DrawStandard();

 private:
  float sigma_;
  uint64_t state_;
};

}  // namespace lsnav::actors::sim
