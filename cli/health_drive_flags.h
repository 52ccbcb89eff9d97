#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "actors/env/health_drive.h"
#include "common/cli/command_line.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::cli {

// The flags `lsnav calibrate` and `lsnav locmap` share: which maps to drive, with which
// drivers, how many trajectories, and optionally a trained policy's checkpoint.
struct HealthDriveFlags {
  common::ConfigFlags config;
  std::vector<std::string> maps = {"train"};
  std::vector<std::string> drivers = {"scripted", "goal_seeker", "wander"};
  int trajectories = 20;
  uint64_t seed = 1;
  std::string checkpoint;

  void AddTo(CLI::App* app);
  // Loads the config (and the checkpoint's policy), drives every map and pools the scans.
  bool Drive(proto::ExperimentConfig* config, std::vector<actors::env::HealthCandidate>* candidates,
             actors::env::HealthDataset* dataset, std::string* error) const;
};

}  // namespace lsnav::cli
