#include "cli/system_benchmark.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "cli/child_process.h"
#include "cli/distributed_training.h"
#include "cli/inprocess_training.h"
#include "common/math/statistics.h"

namespace lsnav::cli {
namespace {

double SelfCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return CpuSeconds(usage);
}

}  // namespace

bool RunSystemBenchmark(const proto::ExperimentConfig& config, int seconds, proto::SystemBenchmark* r,
                        std::string* error) {
  const std::string scratch = (std::filesystem::temp_directory_path() / ("lsnav-bench-" + std::to_string(getpid()))).string();
  const std::atomic<bool> never{false};
  learner::TrainingBudget budget;
  budget.minutes = seconds / 60.0;
  r->set_map(config.simulator().map());
  r->set_seconds_per_run(seconds);
  r->set_transport(proto::TransportKind_Name(config.transport().kind()));

  const double cpu_before = SelfCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  proto::TrainingSummary inprocess;
  if (!RunInProcessTraining(config, budget, scratch + "/inprocess", never, &inprocess, error)) return false;
  const double inprocess_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r->set_inprocess_env_steps_per_s(inprocess.env_steps_per_s());
  r->set_inprocess_sequences_per_s(inprocess.sequences_per_s());
  r->set_inprocess_updates_per_s(inprocess.updates_per_s());
  r->set_inprocess_cpu_cores((SelfCpuSeconds() - cpu_before) / inprocess_wall);

  for (int actors : {1, 2, 4}) {
    DistributedTrainingOptions options;
    options.actors = actors;
    options.budget = budget;
    options.out_dir = scratch + "/actors_" + std::to_string(actors);
    options.learner_log_to_file = true;
    DistributedTrainingResult run;
    if (!RunDistributedTraining(config, options, never, &run, error)) return false;
    proto::SystemScalingPoint* point = r->add_scaling();
    point->set_actors(actors);
    point->set_env_steps_per_s(run.summary.env_steps_per_s());
    point->set_sequences_per_s(run.summary.sequences_per_s());
    point->set_updates_per_s(run.summary.updates_per_s());
    point->set_learner_cpu_cores(run.learner_cpu_seconds / run.train_seconds);
    double actor_cpu = 0;
    for (double c : run.actor_cpu_seconds) actor_cpu += c;
    point->set_actors_cpu_cores(actor_cpu / run.train_seconds);
    if (actors != 2) continue;  // the default launch is the headline
    r->set_actors(actors);
    r->set_env_steps_per_s(point->env_steps_per_s());
    r->set_sequences_per_s(point->sequences_per_s());
    r->set_updates_per_s(point->updates_per_s());
    r->set_learner_cpu_cores(point->learner_cpu_cores());
    for (double c : run.actor_cpu_seconds) r->add_actor_cpu_cores(c / run.train_seconds);
    std::vector<double> latencies;
    for (const auto& status : run.actors) latencies.insert(latencies.end(), status.weights_latency_ms().begin(),
                                                           status.weights_latency_ms().end());
    r->set_weights_latency_p50_ms(common::Quantile(latencies, 0.5));
    r->set_weights_latency_p99_ms(common::Quantile(latencies, 0.99));
    r->set_weights_latency_samples(static_cast<int>(latencies.size()));
  }
  r->set_dds_over_inprocess(r->env_steps_per_s() / r->inprocess_env_steps_per_s());
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  return true;
}

}  // namespace lsnav::cli
