#include "actors/sim/range_noise.h"

#include <array>
#include <random>
#include <vector>

#include "actors/sim/float_sort.h"

namespace lsnav::actors::sim {
namespace {

constexpr int kBits = 16;

// Standard-normal quantiles: the sorted values of a large fixed sample, thinned to
// 2^kBits evenly spaced order statistics.
const std::array<float, 1 << kBits>& Quantiles() {
  static const std::array<float, 1 << kBits> table = [] {
    constexpr int kOversample = 16;
    std::vector<float> sample(static_cast<size_t>(kOversample) << kBits);
    std::mt19937_64 rng(0x5eed);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (float& v : sample) v = normal(rng);
    SortFloats(&sample);  // std::sort's order in a tenth of its time: every process builds this table
    std::array<float, 1 << kBits> t{};
    for (size_t i = 0; i < t.size(); ++i) t[i] = sample[i * kOversample + kOversample / 2];
    return t;
  }();
  return table;
}

uint64_t SplitMix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

RangeNoise::RangeNoise(double sigma, uint64_t seed) : sigma_(static_cast<float>(sigma)) { Reseed(seed); }

void RangeNoise::Reseed(uint64_t seed) { state_ = SplitMix(seed) | 1; }  // xorshift needs a non-zero state

float RangeNoise::DrawStandard() {
  state_ ^= state_ << 13;
  state_ ^= state_ >> 7;
  state_ ^= state_ << 17;
  return Quantiles()[state_ >> (64 - kBits)];
}

}  // namespace lsnav::actors::sim
