#include "cli/bench_command.h"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "actors/env/env_benchmark.h"
#include "actors/env/map_benchmark.h"
#include "actors/sim/sim_benchmark.h"
#include "actors/slam/scanmatch_benchmark.h"
#include "cli/launch/restart_benchmark.h"
#include "cli/launch/system_benchmark.h"
#include "common/cli/command_line.h"
#include "common/cli/json_output.h"
#include "learner/learner_benchmark.h"

namespace lsnav::cli {
namespace {

// One `lsnav bench NAME`: load the config, run `count` iterations, print one JSON object
// with --json or `print`'s table otherwise. Every benchmark shares this shape.
template <typename Result>
CLI::App* AddBenchmark(CLI::App* bench, int* exit_code, const std::string& name, const std::string& description,
                  const std::string& count_flag, const std::string& count_help, int count,
                  std::function<bool(const proto::ExperimentConfig&, int, Result*, std::string*)> run,
                  std::function<void(const Result&)> print) {
  struct Flags {
    common::ConfigFlags config;
    bool json = false;
    int count = 0;
  };
  auto flags = std::make_shared<Flags>();
  flags->count = count;
  CLI::App* cmd = bench->add_subcommand(name, description);
  flags->config.AddTo(cmd);
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->add_option(count_flag, flags->count, count_help)->check(CLI::PositiveNumber)->capture_default_str();
  cmd->callback([flags, exit_code, run, print] {
    proto::ExperimentConfig config;
    std::string error;
    Result result;
    if (!flags->config.Load(&config, &error) || !run(config, flags->count, &result, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      *exit_code = 1;
      return;
    }
    if (flags->json) {
      std::printf("%s\n", common::ToJson(result).c_str());
    } else {
      print(result);
    }
    *exit_code = 0;
  });
  return cmd;
}

void PrintSim(const proto::SimBenchmark& r) {
  std::printf("map %s, %d walls, %d control periods, medians on one core\n", r.map().c_str(), r.num_walls(),
              r.iterations());
  std::printf("  physics, one control period     %8.2f us\n", r.physics_step_us());
  std::printf("  raw %d-sample scan (ours)      %8.2f us\n", r.num_samples(), r.scan_us());
  std::printf("  same scan, b2World::RayCast     %8.2f us  (%.1fx ours)\n", r.box2d_scan_us(),
              r.box2d_over_own_scan_ratio());
  std::printf("  control period + scan           %8.2f us  (%.0f steps/s)\n", r.step_and_scan_us(), r.steps_per_s());
}

void PrintScanMatch(const proto::ScanMatchBenchmark& r) {
  std::printf("map %s, %d raw scans (%d map updates), one core\n", r.map().c_str(), r.scans(), r.map_updates());
  std::printf("  match, median                 %8.1f us\n", r.match_us());
  std::printf("  covariance, median            %8.1f us\n", r.covariance_us());
  std::printf("  map update, median of updates %8.1f us\n", r.update_us());
  std::printf("  amortised per scan            %8.1f us\n", r.amortised_us());
  std::printf("  worst scan                    %8.1f us\n", r.worst_us());
}

void PrintEnv(const proto::EnvBenchmark& r) {
  std::printf("map %s, %d env steps (%d episodes), %d scans per step, one core\n", r.map().c_str(), r.steps(),
              r.episodes(), r.action_repeat());
  std::printf("  env steps/s   %8.0f\n  scans/s       %8.0f\n  step, median  %8.1f us\n", r.env_steps_per_s(),
              r.scans_per_s(), r.step_us());
  std::printf("  both covariance models, timed: %8.0f env steps/s; configured model only x%.3f (median of blocks of %d)\n",
              r.both_models_env_steps_per_s(), r.speedup_over_both_models(), r.block_steps());
}

void PrintMap(const proto::MapBenchmark& r) {
  std::printf("map %s, %d wall segments, start sampler grid of %d cells, medians of %d loads, one core\n",
              r.map().c_str(), r.num_walls(), r.grid_cells(), r.loads());
  std::printf("  NavMap load                 %8.1f ms\n", r.load_ms());
  std::printf("  NavMap load, cached         %8.1f ms\n", r.cached_load_ms());
  std::printf("  start sampler grid          %8.1f ms\n", r.sampler_grid_ms());
  std::printf("  same cells, per-cell rule   %8.1f ms  (x%.1f the grid; %d cells differ)\n", r.per_cell_rule_ms(),
              r.per_cell_rule_over_grid(), r.cells_differing());
}

void PrintLearner(const proto::LearnerBenchmark& r) {
  std::printf("batch %d x %d steps (%d burn-in), %d torch thread(s), medians of %d updates\n", r.batch_size(),
              r.sequence_length(), r.burn_in(), r.torch_threads(), r.updates());
  std::printf("  full update %8.2f ms   bare update %8.2f ms   overhead x%.3f\n", r.update_ms(), r.bare_update_ms(),
              r.overhead_ratio());
  std::printf("  trained steps/s %8.0f\n  inference, batch 1: Eigen %.1f us, libtorch %.1f us\n",
              r.trained_steps_per_s(), r.inference_us_eigen(), r.inference_us_torch());
}

void PrintSystem(const proto::SystemBenchmark& r) {
  std::printf("map %s, %s, %.0f s per run, one after another, medians of %d rounds\n", r.map().c_str(),
              r.transport().c_str(), r.seconds_per_run(), r.repeats());
  std::printf("  in-process        env steps/s %7.0f (steady %4.0f)  sequences/s %5.0f  updates/s %5.1f  cpu %.2f "
              "cores\n",
              r.inprocess_env_steps_per_s(), r.inprocess_steady_env_steps_per_s(), r.inprocess_sequences_per_s(),
              r.inprocess_updates_per_s(), r.inprocess_cpu_cores());
  for (const auto& p : r.scaling()) {
    std::printf("  %d actor(s) + DDS  env steps/s %7.0f (steady %4.0f)  sequences/s %5.0f  updates/s %5.1f  cpu "
                "learner %.2f, actors %.2f\n",
                p.actors(), p.env_steps_per_s(), p.steady_env_steps_per_s(), p.sequences_per_s(), p.updates_per_s(),
                p.learner_cpu_cores(), p.actors_cpu_cores());
  }
  std::printf("  dds over in-process (%d actors) x%.2f steady (rounds:", r.actors(), r.dds_over_inprocess());
  for (double ratio : r.dds_over_inprocess_per_repeat()) std::printf(" %.2f", ratio);
  std::printf("), x%.2f over the whole runs; weights latency p50 %.2f ms, p99 %.2f ms (%d samples)\n",
              r.dds_over_inprocess_whole_run(), r.weights_latency_p50_ms(), r.weights_latency_p99_ms(),
              r.weights_latency_samples());
  if (r.secure_over_plain_per_repeat_size() == 0) return;
  std::printf("  %d actors + DDS Security  steady env steps/s %4.0f: x%.2f of plain (rounds:", r.actors(),
              r.secure_steady_env_steps_per_s(), r.secure_over_plain());
  for (double ratio : r.secure_over_plain_per_repeat()) std::printf(" %.2f", ratio);
  std::printf("); weights latency p50 %.2f ms, p99 %.2f ms (%d samples)\n", r.secure_weights_latency_p50_ms(),
              r.secure_weights_latency_p99_ms(), r.secure_weights_latency_samples());
}

void PrintRestart(const proto::RestartBenchmark& r) {
  std::printf("map %s, actor 1 of 2 killed and started again %d times beside a training learner\n", r.map().c_str(),
              r.restarts());
  std::printf("  spawn to acting with weights, median %6.2f s (slowest %.2f s; each:", r.restart_seconds(),
              r.restart_seconds_max());
  for (double s : r.restart_seconds_each()) std::printf(" %.2f", s);
  std::printf(")\n  spawn to environments built, median %6.2f s\n", r.ready_seconds());
  std::printf("  restarts on stale weights %d; learner updates while restarting %ld\n", r.stale_restarts(),
              static_cast<long>(r.updates_while_restarting()));
}

}  // namespace

void AddBenchCommand(CLI::App* app, int* exit_code) {
  CLI::App* bench = app->add_subcommand("bench", "benchmarks (one JSON object with --json)");
  bench->require_subcommand(1);
  AddBenchmark<proto::SimBenchmark>(bench, exit_code, "sim", "physics and lidar: one control period + one raw scan",
                                    "--iterations", "control periods timed", 20000,
                                    actors::sim::RunSimBenchmark, PrintSim);
  AddBenchmark<proto::ScanMatchBenchmark>(bench, exit_code, "scanmatch",
                                          "localisation per raw scan: match, update, covariance", "--scans",
                                          "scans timed", 5000, actors::slam::RunScanMatchBenchmark, PrintScanMatch);
  AddBenchmark<proto::EnvBenchmark>(bench, exit_code, "env", "full environment steps: physics, scans, matching, reward",
                                    "--steps", "env steps timed", 20000, actors::env::RunEnvBenchmark, PrintEnv);
  AddBenchmark<proto::MapBenchmark>(bench, exit_code, "map",
                                    "map loading, and the start sampler's grid against the per-cell rule", "--loads",
                                    "loads timed", 10, actors::env::RunMapBenchmark, PrintMap);
  AddBenchmark<proto::LearnerBenchmark>(
      bench, exit_code, "learner", "learner updates and batch-1 inference", "--updates", "updates timed", 50,
      [](const proto::ExperimentConfig& config, int updates, proto::LearnerBenchmark* r, std::string*) {
        *r = learner::RunLearnerBenchmark(config, updates);
        return true;
      },
      PrintLearner);
  AddBenchmark<proto::RestartBenchmark>(bench, exit_code, "restart",
                                        "an actor killed and started again beside a training learner: spawn to "
                                        "acting with the current weights",
                                        "--restarts", "restarts timed", 5, launch::RunRestartBenchmark, PrintRestart);
  auto repeats = std::make_shared<int>(3);
  auto security_keys = std::make_shared<std::string>();
  CLI::App* system = AddBenchmark<proto::SystemBenchmark>(
      bench, exit_code, "system", "learner + 1, 2, 4 actor processes over Fast DDS against in-process training",
      "--seconds", "seconds per run", 20,
      [repeats, security_keys](const proto::ExperimentConfig& config, int seconds, proto::SystemBenchmark* r,
                               std::string* error) {
        return launch::RunSystemBenchmark(config, seconds, *repeats, *security_keys, r, error);
      },
      PrintSystem);
  system->add_option("--repeats", *repeats, "rounds of all the runs; the figures are medians")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  system->add_option("--security-keys", *security_keys,
                     "deploy/security/make-keys.sh's directory: also run 2 actors with DDS Security on, each round")
      ->check(CLI::ExistingDirectory);
}

}  // namespace lsnav::cli
