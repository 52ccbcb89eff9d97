#include "learner/n_step.h"

#include <algorithm>
#include <cmath>

namespace lsnav::learner {

std::vector<float> NStepTargets(const std::vector<float>& rewards, const std::vector<float>& discounts,
                                const std::vector<float>& bootstrap, int steps, int batch, int n, double gamma) {
  std::vector<float> targets(static_cast<size_t>(steps) * batch);
  for (int t = 0; t < steps; ++t) {
    const int m = std::min(n, steps - t);
    for (int b = 0; b < batch; ++b) {
      double total = 0, coefficient = 1;
      for (int k = 0; k < m; ++k) {
        total += coefficient * rewards[(t + k) * batch + b];
        coefficient *= gamma * discounts[(t + k) * batch + b];
      }
      targets[t * batch + b] = static_cast<float>(total + coefficient * bootstrap[(t + m) * batch + b]);
    }
  }
  return targets;
}

double RescaleValue(double x, double epsilon) {
  return (x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0) * (std::sqrt(std::abs(x) + 1) - 1) + epsilon * x;
}

double UnrescaleValue(double y, double epsilon) {
  // The closed-form inverse from Pohlen et al. (2018).
  const double sign = y > 0 ? 1.0 : y < 0 ? -1.0 : 0.0;
  const double root = std::sqrt(1 + 4 * epsilon * (std::abs(y) + 1 + epsilon));
  const double u = (root - 1) / (2 * epsilon);
  return sign * (u * u - 1);
}

}  // namespace lsnav::learner
