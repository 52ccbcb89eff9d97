#include "cli/eval_command.h"

#include <cstdio>
#include <memory>

#include "actors/env/rollout.h"
#include "cli/checkpoint_policy.h"
#include "cli/rollout_report.h"
#include "common/cli/command_line.h"
#include "common/cli/json_output.h"

namespace lsnav::cli {
namespace {

struct EvalFlags {
  common::ConfigFlags config;
  std::string checkpoint;
  std::string map;
  std::string scenario;
  std::string pose;
  int episodes = 200;
  uint64_t seed = 1;
  double epsilon = 0;
  bool json = false;
  std::string svg;
};

int Fail(const std::string& error) {
  std::fprintf(stderr, "%s\n", error.c_str());
  return 1;
}

int Run(const EvalFlags& flags) {
  // The environment is the config's (the shipped one by default, so LOST ends episodes
  // for every agent); the network is the checkpoint's own.
  proto::ExperimentConfig config;
  std::string error;
  if (!flags.config.Load(&config, &error)) return Fail(error);
  if (flags.pose == "ground_truth") config.mutable_localisation()->set_pose_source(proto::GROUND_TRUTH);
  if (flags.pose == "scan_matcher") config.mutable_localisation()->set_pose_source(proto::SCAN_MATCHER);
  CheckpointPolicy agent;
  if (!LoadCheckpointPolicy(config, flags.checkpoint, flags.epsilon, flags.seed, &agent, &error)) return Fail(error);
  const auto map = actors::env::NavMap::Load(flags.map.empty() ? config.simulator().map() : flags.map, config, &error);
  actors::env::RolloutResult result;
  const actors::env::RolloutOptions options{flags.scenario, flags.episodes, flags.seed};
  if (map == nullptr || !actors::env::RunRollouts(config, map, agent.policy.get(), options, &result, &error)) {
    return Fail(error);
  }
  if (!flags.svg.empty() && !WriteTrajectorySvg(flags.svg, config, *map, result.trajectories, &error)) return Fail(error);
  proto::RolloutSummary& s = result.summary;
  s.set_policy_commit(agent.commit);
  s.set_policy_config_hash(agent.config_hash);
  if (flags.json) {
    std::printf("%s\n", common::ToJson(s).c_str());
    return 0;
  }
  PrintRolloutSummary(map->map().name() + ", " + flags.checkpoint + ", pose " +
                          proto::PoseSource_Name(config.localisation().pose_source()) +
                          (flags.epsilon > 0 ? ", epsilon " + std::to_string(flags.epsilon) : ", greedy"),
                      s);
  return 0;
}

}  // namespace

void AddEvalCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<EvalFlags>();
  CLI::App* cmd = app->add_subcommand(
      "eval", "evaluate a trained agent (checkpoint.pt or model.pt): outcome rates with 95% intervals, SPL, unsafe entries");
  flags->config.AddTo(cmd);
  cmd->add_option("--checkpoint", flags->checkpoint, "a run's checkpoint.pt or model.pt, or a file in models/")
      ->required();
  cmd->add_option("--map", flags->map, "map name under configs/maps/ or a path (default: simulator.map)");
  cmd->add_option("--scenario", flags->scenario,
                  "scenario name, or 'all' to cycle them with one row each (default: random starts and goals)");
  cmd->add_option("--pose", flags->pose, "scan_matcher or ground_truth (default: localisation.pose_source)")
      ->check(CLI::IsMember({"scan_matcher", "ground_truth"}));
  cmd->add_option("--episodes", flags->episodes, "episodes")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", flags->seed, "seed of starts, goals, noise and exploration")->capture_default_str();
  cmd->add_option("--epsilon", flags->epsilon, "random-action probability (default: greedy)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_flag("--json", flags->json, "print one JSON object (lsnav rollout's, with the policy's provenance)");
  cmd->add_option("--svg", flags->svg, "draw the true and estimated trajectories on the map");
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
