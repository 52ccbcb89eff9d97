#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "actors/env/nav_env.h"
#include "common/nn/eigen_q_network.h"
#include "common/rl/sequence_builder.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors {

// Steps an actor's environments with the Eigen LSTM-DQN policy, epsilon-greedy with one
// epsilon per environment, and cuts their experience into R2D2 sequences that carry the
// recurrent state at their start. New weights are swapped in only between steps, and
// each sequence records the policy version that acted. Not thread-safe: one thread.
class EnvRunner {
 public:
  // The scenario name of the detour curriculum's episodes in their records.
  static constexpr const char* kDetourScenario = "detour_start";

  using SequenceSink = std::function<void(common::Sequence&&)>;
  using EpisodeSink = std::function<void(const proto::EpisodeRecord&, const proto::Trajectory&)>;

  // `epsilons` gives the number of environments and each one's exploration rate. With
  // several maps, each episode runs on one drawn at random.
  EnvRunner(const proto::ExperimentConfig& config, std::vector<std::shared_ptr<const env::NavMap>> maps,
            std::vector<double> epsilons, uint32_t actor_id, uint64_t seed, SequenceSink sequences,
            EpisodeSink episodes);

  // Replaces the policy; takes effect at the next Step().
  void SetWeights(uint64_t version, const std::vector<float>& weights);
  // One step of every environment. Returns false if there are no weights yet.
  bool Step();

  int64_t env_steps() const { return env_steps_; }
  uint64_t policy_version() const { return version_; }

 private:
  struct Slot {
    std::unique_ptr<env::NavEnv> env;
    common::LstmState state;
    std::vector<float> observation;
    std::unique_ptr<common::SequenceBuilder> builder;
    double epsilon;
    std::mt19937_64 rng;
    size_t map = 0;  // index into maps_ of the map `env` runs on
  };
  void Begin(Slot* slot);
  // A random episode on a map drawn from maps_, or with probability
  // actor.detour_start_fraction one of the detour curriculum's (scenario kDetourScenario).
  const std::vector<float>& Reset(Slot* slot);
  static std::vector<float> ToVector(const Eigen::VectorXf& v);

  const proto::ExperimentConfig config_;
  const std::vector<std::shared_ptr<const env::NavMap>> maps_;
  const common::NetworkLayout layout_;
  std::unique_ptr<common::EigenQNetwork> policy_;
  std::vector<Slot> slots_;
  EpisodeSink episodes_;
  uint64_t version_ = 0;
  int64_t env_steps_ = 0;
  std::vector<float> q_;
};

}  // namespace lsnav::actors
