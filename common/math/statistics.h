#pragma once

#include <vector>

namespace lsnav::common {

// The value at rank floor(q * n) of `values` in ascending order (q in [0, 1], clamped to
// the last rank); 0 for no values. Median is q = 0.5. The benchmarks, locdemo and the
// threshold calibration all report quantiles this one way.
double Quantile(std::vector<double> values, double q);
inline double Median(std::vector<double> values) { return Quantile(std::move(values), 0.5); }

}  // namespace lsnav::common
