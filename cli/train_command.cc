#include "cli/train_command.h"

#include <csignal>
#include <cstdio>
#include <memory>

#include "cli/launch/distributed_training.h"
#include "cli/launch/inprocess_training.h"
#include "common/cli/command_line.h"
#include "common/cli/json_output.h"

namespace lsnav::cli {
namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop = true; }

struct TrainFlags {
  common::ConfigFlags config;
  bool inprocess = false;
  int actors = 2;
  std::string map;
  std::string out = "runs/latest";
  std::string security_keys;
  learner::TrainingBudget budget;
};

int Run(const TrainFlags& flags) {
  proto::ExperimentConfig config;
  std::string error;
  if (!flags.config.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (!flags.map.empty()) {
    // "Train on M": the shipped config's training_maps would otherwise outvote it.
    config.mutable_simulator()->set_map(flags.map);
    config.mutable_simulator()->clear_training_maps();
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  proto::TrainingSummary summary;
  bool ok;
  if (flags.inprocess) {
    ok = launch::RunInProcessTraining(config, flags.budget, flags.out, g_stop, &summary, &error);
  } else {
    launch::DistributedTrainingOptions options;
    options.actors = flags.actors;
    options.budget = flags.budget;
    options.out_dir = flags.out;
    options.security_keys = flags.security_keys;
    launch::DistributedTrainingResult result;
    ok = launch::RunDistributedTraining(config, options, g_stop, &result, &error);
    summary = result.summary;
  }
  if (!ok) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("%s\n", common::ToJson(summary).c_str());
  return 0;
}

}  // namespace

void AddTrainCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<TrainFlags>();
  CLI::App* cmd = app->add_subcommand(
      "train", "train the LSTM-DQN: a learner and --actors actor processes over Fast DDS; writes a run directory");
  flags->config.AddTo(cmd);
  cmd->add_flag("--inprocess", flags->inprocess, "step environments in this process, without DDS");
  cmd->add_option("--actors", flags->actors, "lsnav-actor processes (with the learner, over DDS)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--map", flags->map, "train on this map alone (sets simulator.map, clears simulator.training_maps)");
  cmd->add_option("--out", flags->out, "run directory")->capture_default_str();
  cmd->add_option("--minutes", flags->budget.minutes, "wall-clock budget")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--updates", flags->budget.max_updates, "stop after this many learner updates (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--security-keys", flags->security_keys,
                  "DDS Security on, each process with its role's keys from this directory (deploy/security/make-keys.sh)")
      ->check(CLI::ExistingDirectory)
      ->excludes("--inprocess");
  cmd->add_option("--target-success", flags->budget.target_success_rate,
                  "stop once the last-100 success rate reaches this")->check(CLI::Range(0.0, 1.0));
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
