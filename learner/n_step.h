#pragma once

#include <vector>

namespace lsnav::learner {

// n-step double-DQN targets over one batch of sequence steps, all arrays time-major
// [t * batch + b]:
//   G_t = sum_{k < m} gamma^k (prod_{j < k} d_{t+j}) r_{t+k}
//         + gamma^m (prod_{j < m} d_{t+j}) bootstrap_{t+m},     m = min(n, steps - t),
// where d is the per-step discount (0 after a terminal step, which cuts everything
// after it) and bootstrap has steps + 1 rows (the last row bootstraps the final steps).
// Near the sequence's end the sum is truncated and bootstraps from its last state.
std::vector<float> NStepTargets(const std::vector<float>& rewards, const std::vector<float>& discounts,
                                const std::vector<float>& bootstrap, int steps, int batch, int n, double gamma);

// R2D2's value rescaling h(x) = sign(x)(sqrt(|x| + 1) - 1) + eps x and its inverse.
double RescaleValue(double x, double epsilon);
double UnrescaleValue(double y, double epsilon);

}  // namespace lsnav::learner
