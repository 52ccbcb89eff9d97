#pragma once

#include <vector>

namespace lsnav::learner {

// The learner's targets, as pure functions over one batch of sequences; every array is
// time-major [t * batch + b].

// n-step targets:
//   G_t = sum_{k < m} gamma^k (prod_{j < k} d_{t+j}) r_{t+k}
//         + gamma^m (prod_{j < m} d_{t+j}) bootstrap_{t+m},
// where d is the per-step discount (0 after a terminal step, which cuts everything
// after it), m = min(n, steps - t, the valid steps from t on) and bootstrap has steps + 1
// rows. So near the sequence's end, and at the last real step of an episode cut short
// (a timeout, whose padding follows), the sum is truncated and bootstraps from the
// observation after the last real step, which the sequence stores there. Padding steps
// (valid 0) get 0.
std::vector<float> NStepTargets(const std::vector<float>& rewards, const std::vector<float>& discounts,
                                const std::vector<float>& valid, const std::vector<float>& bootstrap, int steps,
                                int batch, int n, double gamma);

// The bootstrap values max-ish_a Q(s, a) for q arrays [rows, batch, actions]: double DQN
// evaluates the online network's argmax with the target network, plain DQN takes the
// target network's max.
std::vector<float> BootstrapValues(const float* q_online, const float* q_target, int rows, int batch, int actions,
                                   bool double_dqn);

// Which steps are trained (1) rather than only burnt in or padding (0): valid steps from
// `burn_in` on, and every valid step of a sequence that starts its episode, whose stored
// initial state is exact (R2D2 burns in because a stored state is stale; an episode's
// first state is not).
std::vector<float> TrainedSteps(const std::vector<float>& valid, const std::vector<bool>& starts_episode, int steps,
                                int batch, int burn_in);

// R2D2's value rescaling h(x) = sign(x)(sqrt(|x| + 1) - 1) + eps x and its inverse.
double RescaleValue(double x, double epsilon);
double UnrescaleValue(double y, double epsilon);

}  // namespace lsnav::learner
