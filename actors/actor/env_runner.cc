#include "actors/actor/env_runner.h"

#include <algorithm>

namespace lsnav::actors {

EnvRunner::EnvRunner(const proto::ExperimentConfig& config, std::vector<std::shared_ptr<const env::NavMap>> maps,
                     std::vector<double> epsilons, uint32_t actor_id, uint64_t seed, SequenceSink sequences,
                     EpisodeSink episodes)
    : config_(config), maps_(std::move(maps)), layout_(config.network()), episodes_(std::move(episodes)),
      q_(config.network().num_actions()) {
  for (size_t i = 0; i < epsilons.size(); ++i) {
    Slot slot;
    const uint64_t env_seed = seed * 1000003 + i;
    slot.env = std::make_unique<env::NavEnv>(config, maps_.at(0), env_seed);
    slot.builder = std::make_unique<common::SequenceBuilder>(
        config.replay().sequence_length(), config.replay().sequence_overlap(), config.network().input_size(),
        sequences);
    slot.builder->set_actor_id(actor_id);
    slot.epsilon = epsilons[i];
    slot.rng.seed(env_seed ^ 0xabcdef);
    slots_.push_back(std::move(slot));
  }
}

std::vector<float> EnvRunner::ToVector(const Eigen::VectorXf& v) { return std::vector<float>(v.data(), v.data() + v.size()); }

void EnvRunner::SetWeights(uint64_t version, const std::vector<float>& weights) {
  policy_ = std::make_unique<common::EigenQNetwork>(layout_, weights);
  version_ = version;
  for (Slot& slot : slots_) slot.builder->set_policy_version(version);
  if (slots_.empty() || !slots_[0].observation.empty()) return;
  for (Slot& slot : slots_) Begin(&slot);
}

const std::vector<float>& EnvRunner::Reset(Slot* slot) {
  if (maps_.size() > 1) {
    const size_t map = std::uniform_int_distribution<size_t>(0, maps_.size() - 1)(slot->rng);
    // A new map needs a new world and scan matcher; the episode would reset both anyway.
    if (map != slot->map) slot->env = std::make_unique<env::NavEnv>(config_, maps_[map], slot->rng());
    slot->map = map;
  }
  const sim::DetourStarts* detours = maps_[slot->map]->detour_starts();
  common::Pose2 start;
  Eigen::Vector2d goal;
  if (detours != nullptr &&
      std::uniform_real_distribution<double>(0, 1)(slot->rng) < config_.actor().detour_start_fraction() &&
      detours->Sample(&slot->rng, &start, &goal)) {
    return slot->env->ResetTo(start, goal, kDetourScenario);
  }
  return slot->env->Reset();
}

void EnvRunner::Begin(Slot* slot) {
  slot->observation = Reset(slot);
  slot->state = policy_->InitialState();
  slot->builder->Begin(slot->observation, ToVector(slot->state.h), ToVector(slot->state.c));
}

bool EnvRunner::Step() {
  if (policy_ == nullptr) return false;
  for (Slot& slot : slots_) {
    policy_->Forward(slot.observation.data(), &slot.state, q_.data());
    int action = static_cast<int>(std::max_element(q_.begin(), q_.end()) - q_.begin());
    if (std::uniform_real_distribution<double>(0, 1)(slot.rng) < slot.epsilon) {
      action = std::uniform_int_distribution<int>(0, static_cast<int>(q_.size()) - 1)(slot.rng);
    }
    const env::EnvStep& step = slot.env->Step(action);
    ++env_steps_;
    // A timeout cuts the episode without a terminal state: the value is bootstrapped.
    const bool terminal = step.done && step.outcome != proto::TIMEOUT;
    slot.builder->Add(action, static_cast<float>(step.reward), terminal, step.observation, ToVector(slot.state.h),
                      ToVector(slot.state.c));
    if (!step.done) {
      slot.observation = step.observation;
      continue;
    }
    if (!terminal) slot.builder->Truncate();
    if (episodes_) {
      proto::EpisodeRecord record = slot.env->record();
      record.set_policy_version(version_);
      record.set_epsilon(slot.epsilon);
      episodes_(record, slot.env->trajectory());
    }
    Begin(&slot);
  }
  return true;
}

}  // namespace lsnav::actors
