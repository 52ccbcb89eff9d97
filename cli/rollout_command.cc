#include "cli/rollout_command.h"

#include <cstdio>
#include <memory>

#include "actors/env/baseline_policies.h"
#include "actors/env/rollout.h"
#include "cli/rollout_report.h"
#include "common/cli/command_line.h"
#include "common/cli/json_output.h"

namespace lsnav::cli {
namespace {

struct RolloutFlags {
  common::ConfigFlags config;
  std::string map;
  std::string scenario;
  std::string policy = "goal_seeker";
  std::string pose;
  int episodes = 100;
  uint64_t seed = 1;
  bool json = false;
  std::string svg;
};

int Run(const RolloutFlags& flags) {
  proto::ExperimentConfig config;
  std::string error;
  if (!flags.config.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (flags.pose == "ground_truth") config.mutable_localisation()->set_pose_source(proto::GROUND_TRUTH);
  if (flags.pose == "scan_matcher") config.mutable_localisation()->set_pose_source(proto::SCAN_MATCHER);
  const std::vector<double> omegas(config.env().actions().angular_velocities().begin(),
                                   config.env().actions().angular_velocities().end());
  const auto map = actors::env::NavMap::Load(flags.map.empty() ? config.simulator().map() : flags.map, config, &error);
  const auto policy = map ? actors::env::MakeBaselinePolicy(flags.policy, omegas, flags.seed, &error) : nullptr;
  actors::env::RolloutResult result;
  actors::env::RolloutOptions options{flags.scenario, flags.episodes, flags.seed};
  if (map == nullptr || policy == nullptr ||
      !actors::env::RunRollouts(config, map, policy.get(), options, &result, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (!flags.svg.empty() && !WriteTrajectorySvg(flags.svg, config, *map, result.trajectories, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const proto::RolloutSummary& s = result.summary;
  if (flags.json) {
    std::printf("%s\n", common::ToJson(s).c_str());
    return 0;
  }
  PrintRolloutSummary(map->map().name() + ", " + flags.policy + ", pose " +
                          proto::PoseSource_Name(config.localisation().pose_source()),
                      s);
  return 0;
}

}  // namespace

void AddRolloutCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<RolloutFlags>();
  CLI::App* cmd = app->add_subcommand("rollout", "run a baseline policy: outcome rates, SPL, unsafe entries");
  flags->config.AddTo(cmd);
  cmd->add_option("--map", flags->map, "map name under configs/maps/ or a path (default: simulator.map)");
  cmd->add_option("--scenario", flags->scenario, "scenario name, or 'all' to cycle them (default: random starts)");
  cmd->add_option("--policy", flags->policy, "goal_seeker or random")
      ->check(CLI::IsMember({"goal_seeker", "random"}))->capture_default_str();
  cmd->add_option("--pose", flags->pose, "scan_matcher or ground_truth (default: localisation.pose_source)")
      ->check(CLI::IsMember({"scan_matcher", "ground_truth"}));
  cmd->add_option("--episodes", flags->episodes, "episodes")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", flags->seed, "seed")->capture_default_str();
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->add_option("--svg", flags->svg, "draw the trajectories on the map");
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
