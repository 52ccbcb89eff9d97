#include "learner/n_step.h"

#include <algorithm>
#include <cmath>

namespace lsnav::learner {

std::vector<float> NStepTargets(const std::vector<float>& rewards, const std::vector<float>& discounts,
                                const std::vector<float>& valid, const std::vector<float>& bootstrap, int steps,
                                int batch, int n, double gamma) {
  std::vector<float> targets(static_cast<size_t>(steps) * batch, 0.0f);
  for (int b = 0; b < batch; ++b) {
    for (int t = 0; t < steps; ++t) {
      if (valid[t * batch + b] == 0) continue;
      double total = 0, coefficient = 1;
      int k = 0;
      for (; k < n && t + k < steps && valid[(t + k) * batch + b] != 0; ++k) {
        total += coefficient * rewards[(t + k) * batch + b];
        coefficient *= gamma * discounts[(t + k) * batch + b];
      }
      targets[t * batch + b] = static_cast<float>(total + coefficient * bootstrap[(t + k) * batch + b]);
    }
  }
  return targets;
}

std::vector<float> BootstrapValues(const float* q_online, const float* q_target, int rows, int batch, int actions,
                                   bool double_dqn) {
  std::vector<float> values(static_cast<size_t>(rows) * batch);
  for (size_t i = 0; i < values.size(); ++i) {
    const float* chooser = (double_dqn ? q_online : q_target) + i * actions;
    const int best = static_cast<int>(std::max_element(chooser, chooser + actions) - chooser);
    values[i] = q_target[i * actions + best];
  }
  return values;
}

std::vector<float> TrainedSteps(const std::vector<float>& valid, const std::vector<bool>& starts_episode, int steps,
                                int batch, int burn_in) {
  std::vector<float> trained(valid.size(), 0.0f);
  for (int t = 0; t < steps; ++t) {
    for (int b = 0; b < batch; ++b) {
      const bool past_burn_in = t >= burn_in || starts_episode[b];
      trained[t * batch + b] = valid[t * batch + b] != 0 && past_burn_in ? 1.0f : 0.0f;
    }
  }
  return trained;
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
