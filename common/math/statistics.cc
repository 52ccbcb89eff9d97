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

}  // namespace lsnav::common
