#include "common/rl/sequence_builder.h"

#include <algorithm>
#include <cstddef>

namespace lsnav::common {

SequenceBuilder::SequenceBuilder(int length, int overlap, int observation_size, Emit emit)
    : length_(length), stride_(length - overlap), observation_size_(observation_size), emit_(std::move(emit)) {}

void SequenceBuilder::Begin(const std::vector<float>& observation, const std::vector<float>& h,
                            const std::vector<float>& c) {
  episode_.clear();
  next_start_ = 0;
  pending_observation_ = observation;
  pending_h_ = h;
  pending_c_ = c;
}

void SequenceBuilder::Add(int action, float reward, bool terminal, const std::vector<float>& next_observation,
                          const std::vector<float>& h, const std::vector<float>& c) {
  episode_.push_back({pending_observation_, pending_h_, pending_c_, action, reward, terminal ? 0.0f : 1.0f});
  pending_observation_ = next_observation;
  pending_h_ = h;
  pending_c_ = c;
  // A full sequence is ready once `length` steps exist from its start.
  while (episode_.size() >= next_start_ + length_) {
    EmitFrom(next_start_, length_);
    next_start_ += stride_;
  }
  if (terminal) Truncate();
}

void SequenceBuilder::Truncate() {
  // Emitted sequences cover steps up to the last one's end; a padded sequence from the
  // next stride point covers whatever is left.
  const size_t steps = episode_.size();
  const size_t covered_until = next_start_ == 0 ? 0 : next_start_ - stride_ + length_;
  if (steps > covered_until) EmitFrom(next_start_, steps - next_start_);
  episode_.clear();
  next_start_ = 0;
}

void SequenceBuilder::EmitFrom(size_t first, size_t count) {
  Sequence s;
  s.length = length_;
  s.observation_size = observation_size_;
  s.actor_id = actor_id_;
  s.policy_version = policy_version_;
  s.starts_episode = first == 0;
  s.observations.assign(static_cast<size_t>(length_ + 1) * observation_size_, 0.0f);
  s.actions.assign(length_, 0);
  s.rewards.assign(length_, 0.0f);
  s.discounts.assign(length_, 0.0f);
  s.valid.assign(length_, 0);
  s.initial_h = episode_[first].h;
  s.initial_c = episode_[first].c;
  for (size_t k = 0; k < count; ++k) {
    const Step& step = episode_[first + k];
    std::copy(step.observation.begin(), step.observation.end(), s.observations.begin() + k * observation_size_);
    s.actions[k] = step.action;
    s.rewards[k] = step.reward;
    s.discounts[k] = step.discount;
    s.valid[k] = 1;
  }
  // The observation after the last real step bootstraps the final targets.
  const std::vector<float>& after =
      first + count < episode_.size() ? episode_[first + count].observation : pending_observation_;
  std::copy(after.begin(), after.end(), s.observations.begin() + count * observation_size_);
  emit_(std::move(s));
}

}  // namespace lsnav::common
