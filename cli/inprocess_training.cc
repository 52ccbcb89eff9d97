#include "cli/inprocess_training.h"

#include <fmt/format.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "actors/actor/env_runner.h"
#include "actors/actor/exploration.h"
#include "actors/sim/trajectory_file.h"

namespace lsnav::cli {
namespace {

constexpr auto kWait = std::chrono::milliseconds(100);
constexpr int kTrajectoryEvery = 10;  // episodes between saved trajectories

// The newest weights, handed from the training thread to the environment thread.
class WeightsMailbox {
 public:
  void Publish(uint64_t version, const std::vector<float>& weights) {
    std::lock_guard<std::mutex> lock(mutex_);
    version_ = version;
    weights_ = weights;
    fresh_ = true;
  }
  // Copies the weights out if they changed since the last call.
  bool Fetch(uint64_t* version, std::vector<float>* weights) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return false;
    fresh_ = false;
    *version = version_;
    *weights = weights_;
    return true;
  }

 private:
  std::mutex mutex_;
  bool fresh_ = false;
  uint64_t version_ = 0;
  std::vector<float> weights_;
};

}  // namespace

bool RunInProcessTraining(const proto::ExperimentConfig& config, const learner::TrainingBudget& budget,
                          const std::string& out_dir, const std::atomic<bool>& stop,
                          proto::TrainingSummary* summary, std::string* error) {
  const auto map = actors::env::NavMap::Load(config.simulator().map(), config, error);
  if (map == nullptr) return false;
  WeightsMailbox mailbox;
  auto run = learner::TrainingRun::Open(
      config, out_dir, false, [&](uint64_t version, const std::vector<float>& w) { mailbox.Publish(version, w); },
      error);
  if (run == nullptr) return false;
  actors::sim::TrajectoryWriter trajectories(out_dir + "/trajectories.jsonl");
  std::atomic<bool> done{false};
  std::atomic<int64_t> env_steps{0}, sequences{0};
  const std::vector<double> epsilons = actors::ActorEpsilons(config.actor(), 0, 1);

  run->Start();
  std::thread environments([&] {
    int64_t episodes = 0;
    actors::EnvRunner runner(
        config, map, epsilons, 0, config.seed(),
        [&](common::Sequence&& sequence) {
          while (!done && !run->Insert(sequence, kWait)) {
          }
          ++sequences;
        },
        [&](const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) {
          run->AddEpisode(record);
          if (++episodes % kTrajectoryEvery == 0) trajectories.Append(trajectory);
        });
    uint64_t version = 0;
    std::vector<float> weights;
    while (!done) {
      if (mailbox.Fetch(&version, &weights)) runner.SetWeights(version, weights);
      runner.Step();
      env_steps = runner.env_steps();
    }
  });
  const auto start = std::chrono::steady_clock::now();
  run->RunUntil(budget, stop, [&] {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return fmt::format("env steps {} ({:.0f}/s)", env_steps.load(), env_steps / seconds);
  });
  done = true;
  run->Stop();
  environments.join();
  if (!run->Finish(summary, error)) return false;
  summary->set_env_steps(env_steps);
  summary->set_env_steps_per_s(env_steps / summary->wall_seconds());
  summary->set_sequences_per_s(sequences / summary->wall_seconds());
  return run->WriteSummary(*summary, error);
}

}  // namespace lsnav::cli
