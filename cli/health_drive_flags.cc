#include "cli/health_drive_flags.h"

#include <algorithm>
#include <memory>

#include "cli/checkpoint_policy.h"

namespace lsnav::cli {

void HealthDriveFlags::AddTo(CLI::App* app) {
  config.AddTo(app);
  app->add_option("--map", maps, "maps to drive, pooled (repeat or separate with commas)")
      ->delimiter(',')->capture_default_str();
  app->add_option("--drivers", drivers, "scripted, goal_seeker, wander (and policy with --checkpoint)")
      ->delimiter(',')->capture_default_str();
  app->add_option("--trajectories", trajectories, "trajectories per driver and map")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--seed", seed, "seed")->capture_default_str();
  app->add_option("--checkpoint", checkpoint,
                  "a trained agent's checkpoint.pt or model.pt: also drive its greedy policy");
}

bool HealthDriveFlags::Drive(proto::ExperimentConfig* loaded, std::vector<actors::env::HealthCandidate>* candidates,
                             actors::env::HealthDataset* dataset, std::string* error) const {
  if (!config.Load(loaded, error)) return false;
  *candidates = actors::env::StandardCandidates(loaded->localisation().lost_detector());
  CheckpointPolicy policy;
  actors::env::HealthDriveOptions options;
  options.drivers = drivers;
  options.trajectories = trajectories;
  options.seed = seed;
  if (!checkpoint.empty()) {
    if (!LoadCheckpointPolicy(*loaded, checkpoint, 0, seed, &policy, error)) return false;
    options.policy = policy.policy.get();
    if (std::find(drivers.begin(), drivers.end(), "policy") == drivers.end()) options.drivers.push_back("policy");
  }
  for (const std::string& map : maps) {
    actors::env::HealthDataset one;
    if (!actors::env::DriveForHealth(*loaded, map, *candidates, options, &one, error)) return false;
    dataset->Append(one);
  }
  return true;
}

}  // namespace lsnav::cli
