#include "common/math/statistics.h"

#include <algorithm>
#include <cmath>

namespace lsnav::common {

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t rank = std::min(values.size() - 1, static_cast<size_t>(std::floor(q * values.size())));
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[rank];
}

RateInterval WilsonInterval(int hits, int trials, double z) {
  if (trials <= 0) return {};
  const double n = trials, p = hits / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

RateInterval DifferenceInterval(int hits1, int trials1, int hits2, int trials2, double z) {
  if (trials1 <= 0 || trials2 <= 0) return {-1, 1};
  const double p1 = static_cast<double>(hits1) / trials1, p2 = static_cast<double>(hits2) / trials2;
  const RateInterval a = WilsonInterval(hits1, trials1, z), b = WilsonInterval(hits2, trials2, z);
  const double d = p1 - p2;
  return {std::max(-1.0, d - std::hypot(p1 - a.low, b.high - p2)), std::min(1.0, d + std::hypot(a.high - p1, p2 - b.low))};
}

}  // namespace lsnav::common
