#pragma once

#include <vector>

namespace lsnav::common {

// The value at rank floor(q * n) of `values` in ascending order (q in [0, 1], clamped to
// the last rank); 0 for no values. Median is q = 0.5. The benchmarks, locdemo and the
// threshold calibration all report quantiles this one way.
double Quantile(std::vector<double> values, double q);
inline double Median(std::vector<double> values) { return Quantile(std::move(values), 0.5); }

// The Wilson score interval of a rate of `hits` in `trials` at normal quantile z (1.96:
// 95%). Unlike p +- z*sqrt(p(1-p)/n), it stays inside [0, 1] and is not empty at 0 or n
// hits, which evaluation rates near 0% and 100% need. {0, 1} for no trials.
struct RateInterval {
  double low = 0, high = 1;
};
RateInterval WilsonInterval(int hits, int trials, double z = 1.96);

// Newcombe's hybrid score interval (his method 10) of the difference of two rates,
// hits1/trials1 - hits2/trials2, built from their Wilson intervals; within [-1, 1].
RateInterval DifferenceInterval(int hits1, int trials1, int hits2, int trials2, double z = 1.96);

}  // namespace lsnav::common
