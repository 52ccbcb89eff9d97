#include "cli/bench_command.h"

#include <cstdio>
#include <memory>

#include "actors/env/env_benchmark.h"
#include "actors/sim/sim_benchmark.h"
#include "actors/slam/scanmatch_benchmark.h"
#include "common/cli/command_line.h"
#include "learner/learner_benchmark.h"
#include "common/cli/json_output.h"

namespace lsnav::cli {
namespace {

struct SimFlags {
  common::ConfigFlags config;
  bool json = false;
  int iterations = 20000;
};

int RunSim(const SimFlags& flags) {
  proto::ExperimentConfig config;
  std::string error;
  proto::SimBenchmark result;
  if (!flags.config.Load(&config, &error) ||
      !actors::sim::RunSimBenchmark(config, flags.iterations, &result, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (flags.json) {
    std::printf("%s\n", common::ToJson(result).c_str());
    return 0;
  }
  std::printf("map %s, %d walls, %d control periods, medians on one core\n", result.map().c_str(),
              result.num_walls(), result.iterations());
  std::printf("  physics, one control period     %8.2f us\n", result.physics_step_us());
  std::printf("  raw %d-sample scan (ours)      %8.2f us\n", result.num_samples(), result.scan_us());
  std::printf("  same scan, b2World::RayCast     %8.2f us  (%.1fx ours)\n", result.box2d_scan_us(),
              result.box2d_over_own_scan_ratio());
  std::printf("  control period + scan           %8.2f us  (%.0f steps/s)\n",
              result.step_and_scan_us(), result.steps_per_s());
  return 0;
}

struct ScanMatchFlags {
  common::ConfigFlags config;
  bool json = false;
  int scans = 5000;
};

int RunScanMatch(const ScanMatchFlags& flags) {
  proto::ExperimentConfig config;
  std::string error;
  proto::ScanMatchBenchmark result;
  if (!flags.config.Load(&config, &error) ||
      !actors::slam::RunScanMatchBenchmark(config, flags.scans, &result, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (flags.json) {
    std::printf("%s\n", common::ToJson(result).c_str());
    return 0;
  }
  std::printf("map %s, %d raw scans (%d map updates), one core\n", result.map().c_str(), result.scans(),
              result.map_updates());
  std::printf("  match, median                 %8.1f us\n", result.match_us());
  std::printf("  covariance, median            %8.1f us\n", result.covariance_us());
  std::printf("  map update, median of updates %8.1f us\n", result.update_us());
  std::printf("  amortised per scan            %8.1f us\n", result.amortised_us());
  std::printf("  worst scan                    %8.1f us\n", result.worst_us());
  return 0;
}

struct EnvFlags {
  common::ConfigFlags config;
  bool json = false;
  int steps = 20000;
};

int RunEnv(const EnvFlags& flags) {
  proto::ExperimentConfig config;
  std::string error;
  proto::EnvBenchmark result;
  if (!flags.config.Load(&config, &error) || !actors::env::RunEnvBenchmark(config, flags.steps, &result, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (flags.json) {
    std::printf("%s\n", common::ToJson(result).c_str());
    return 0;
  }
  std::printf("map %s, %d env steps (%d episodes), %d scans per step, one core\n", result.map().c_str(),
              result.steps(), result.episodes(), result.action_repeat());
  std::printf("  env steps/s   %8.0f\n  scans/s       %8.0f\n  step, median  %8.1f us\n", result.env_steps_per_s(),
              result.scans_per_s(), result.step_us());
  return 0;
}

struct LearnerFlags {
  common::ConfigFlags config;
  bool json = false;
  int updates = 50;
};

int RunLearner(const LearnerFlags& flags) {
  proto::ExperimentConfig config;
  std::string error;
  if (!flags.config.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const proto::LearnerBenchmark r = learner::RunLearnerBenchmark(config, flags.updates);
  if (flags.json) {
    std::printf("%s\n", common::ToJson(r).c_str());
    return 0;
  }
  std::printf("batch %d x %d steps (%d burn-in), %d torch thread(s), medians of %d updates\n", r.batch_size(),
              r.sequence_length(), r.burn_in(), r.torch_threads(), r.updates());
  std::printf("  full update %8.2f ms   bare update %8.2f ms   overhead x%.3f\n", r.update_ms(), r.bare_update_ms(),
              r.overhead_ratio());
  std::printf("  trained steps/s %8.0f\n  inference, batch 1: Eigen %.1f us, libtorch %.1f us\n",
              r.trained_steps_per_s(), r.inference_us_eigen(), r.inference_us_torch());
  return 0;
}

}  // namespace

void AddBenchCommand(CLI::App* app, int* exit_code) {
  CLI::App* bench = app->add_subcommand("bench", "benchmarks (one JSON object with --json)");
  bench->require_subcommand(1);

  auto sim = std::make_shared<SimFlags>();
  CLI::App* sim_cmd = bench->add_subcommand("sim", "physics and lidar: one control period + one raw scan");
  sim->config.AddTo(sim_cmd);
  sim_cmd->add_flag("--json", sim->json, "print one JSON object");
  sim_cmd->add_option("--iterations", sim->iterations, "control periods timed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sim_cmd->callback([sim, exit_code] { *exit_code = RunSim(*sim); });

  auto scanmatch = std::make_shared<ScanMatchFlags>();
  CLI::App* scanmatch_cmd = bench->add_subcommand("scanmatch", "localisation per raw scan: match, update, covariance");
  scanmatch->config.AddTo(scanmatch_cmd);
  scanmatch_cmd->add_flag("--json", scanmatch->json, "print one JSON object");
  scanmatch_cmd->add_option("--scans", scanmatch->scans, "scans timed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  scanmatch_cmd->callback([scanmatch, exit_code] { *exit_code = RunScanMatch(*scanmatch); });

  auto env = std::make_shared<EnvFlags>();
  CLI::App* env_cmd = bench->add_subcommand("env", "full environment steps: physics, scans, matching, reward");
  env->config.AddTo(env_cmd);
  env_cmd->add_flag("--json", env->json, "print one JSON object");
  env_cmd->add_option("--steps", env->steps, "env steps timed")->check(CLI::PositiveNumber)->capture_default_str();
  env_cmd->callback([env, exit_code] { *exit_code = RunEnv(*env); });

  auto learner_flags = std::make_shared<LearnerFlags>();
  CLI::App* learner_cmd = bench->add_subcommand("learner", "learner updates and batch-1 inference");
  learner_flags->config.AddTo(learner_cmd);
  learner_cmd->add_flag("--json", learner_flags->json, "print one JSON object");
  learner_cmd->add_option("--updates", learner_flags->updates, "updates timed")->check(CLI::PositiveNumber)->capture_default_str();
  learner_cmd->callback([learner_flags, exit_code] { *exit_code = RunLearner(*learner_flags); });
}

}  // namespace lsnav::cli
