#include "cli/launch/inprocess_training.h"

#include <fmt/format.h>

#include <memory>
#include <thread>

#include "actors/actor/actor_loop.h"
#include "cli/launch/inprocess_link.h"

namespace lsnav::cli::launch {
namespace {

constexpr int kTrajectoryEvery = 10;  // episodes between saved trajectories

}  // namespace

bool RunInProcessTraining(const proto::ExperimentConfig& config, const learner::TrainingBudget& budget,
                          const std::string& out_dir, const std::atomic<bool>& stop,
                          proto::TrainingSummary* summary, std::string* error) {
  auto maps = actors::env::NavMap::LoadTraining(config, error);
  if (maps.empty()) return false;
  // The link opens trajectories.jsonl, so it comes after Open has made the directory;
  // the weights reach it only from Start() on.
  std::unique_ptr<InProcessLink> link;
  auto run = learner::TrainingRun::Open(
      config, out_dir, false, [&link](uint64_t version, const std::vector<float>& w) { link->Publish(version, w); },
      error);
  if (run == nullptr) return false;
  link = std::make_unique<InProcessLink>(out_dir + "/trajectories.jsonl", kTrajectoryEvery);
  link->set_run(run.get());
  actors::ActorLoop actor(config, std::move(maps), actors::ActorIdentity{}, link.get(), link.get());
  std::atomic<bool> actor_stop{false};
  std::string actor_error;
  run->Start();
  std::thread acting([&] { actor.Run(actor_stop, &actor_error); });
  run->RunUntil(budget, stop, [&] {
    return fmt::format("env steps {} ({:.0f}/s)", actor.env_steps(), actor.env_steps() / actor.Seconds());
  });
  run->Stop();
  actor_stop = true;
  acting.join();
  if (!actor_error.empty()) {
    *error = "lsnav train --inprocess: " + actor_error;
    return false;
  }
  return run->Finish(summary, error);
}

}  // namespace lsnav::cli::launch
