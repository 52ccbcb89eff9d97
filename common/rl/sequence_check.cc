#include "common/rl/sequence_check.h"

#include <algorithm>
#include <cmath>

#include "common/nn/network_layout.h"

namespace lsnav::common {
namespace {

bool AllFinite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

bool AllWithin(const std::vector<float>& v, double bound) {
  return std::all_of(v.begin(), v.end(), [bound](float x) { return std::abs(x) <= bound; });
}

}  // namespace

double MaxShapingProgressM(const proto::ExperimentConfig& config) {
  const auto& matcher = config.localisation().scan_matcher();
  const int iterations = std::max(0, matcher.num_levels() - 1) * matcher.coarse_iterations() + matcher.fine_iterations();
  const double scan_motion = iterations * matcher.max_translation_step_m() +
                             config.robot().max_linear_velocity() * config.simulator().scan_period_s();
  return std::max(1, config.env().action_repeat()) * scan_motion;
}

SequenceShape SequenceShapeOf(const proto::ExperimentConfig& config) {
  const auto& network = config.network();
  const auto& reward = config.env().reward();
  SequenceShape shape;
  shape.length = config.replay().sequence_length();
  shape.observation_size = network.input_size();
  shape.hidden_size = network.recurrent() ? network.lstm_hidden_size() : 0;
  shape.layout_hash = NetworkLayout(network).hash();
  shape.num_actions = network.num_actions();
  // Eq. 8's terminal rewards replace shaping; a running step pays shaping and the
  // near-wall penalty.
  const double running = std::abs(reward.distance_rate()) * MaxShapingProgressM(config) +
                         std::abs(reward.near_wall_penalty());
  shape.max_abs_reward = std::max({std::abs(reward.r_lost()), std::abs(reward.r_collision()),
                                   std::abs(reward.r_goal()), std::abs(reward.r_false_arrival()), running});
  shape.max_abs_cell = std::max(1, config.env().max_steps());
  const double gamma = std::clamp(config.learner().gamma(), 0.0, 0.9999);
  shape.max_priority = 2 * shape.max_abs_reward / (1 - gamma);
  return shape;
}

const char* SequenceRejection(const Sequence& s, const SequenceShape& shape) {
  const size_t length = shape.length, obs = shape.observation_size, hidden = shape.hidden_size;
  if (s.length != shape.length || s.observation_size != shape.observation_size ||
      s.observations.size() != (length + 1) * obs || s.actions.size() != length || s.rewards.size() != length ||
      s.discounts.size() != length || s.valid.size() != length || s.initial_h.size() != hidden ||
      s.initial_c.size() != hidden) {
    return "shape";
  }
  if (!AllFinite(s.observations) || !AllFinite(s.rewards) || !AllFinite(s.discounts) || !AllFinite(s.initial_h) ||
      !AllFinite(s.initial_c) || !std::isfinite(s.priority)) {
    return "non_finite";
  }
  // Padding steps are gathered by the trainer too, so every action must index a Q-value.
  if (!std::all_of(s.actions.begin(), s.actions.end(), [&](int32_t a) { return a >= 0 && a < shape.num_actions; })) {
    return "action";
  }
  if (!AllWithin(s.rewards, shape.max_abs_reward)) return "reward";
  if (!std::all_of(s.discounts.begin(), s.discounts.end(), [](float d) { return d >= 0 && d <= 1; })) {
    return "discount";
  }
  if (!std::all_of(s.valid.begin(), s.valid.end(), [](uint8_t v) { return v <= 1; })) return "valid";
  // h = o * tanh(c) lies in [-1, 1].
  if (!AllWithin(s.initial_h, 1.0) || !AllWithin(s.initial_c, shape.max_abs_cell)) return "lstm_state";
  if (s.priority > shape.max_priority) return "priority";
  return nullptr;
}

}  // namespace lsnav::common
