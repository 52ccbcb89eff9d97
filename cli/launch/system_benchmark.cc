#include "cli/launch/system_benchmark.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <vector>

#include "cli/launch/child_process.h"
#include "cli/launch/distributed_training.h"
#include "cli/launch/inprocess_training.h"
#include "common/math/statistics.h"

namespace lsnav::cli::launch {
namespace {

constexpr int kHeadlineActors = 2;  // the default launch

double SelfCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return CpuSeconds(usage);
}

// One configuration's figures over the repeats; each field is reported as its median.
struct Samples {
  std::vector<double> env_steps, steady_env_steps, sequences, updates, learner_cpu, actors_cpu;
  std::vector<std::vector<double>> per_actor_cpu;  // [repeat][actor]
};

double Median(const std::vector<double>& values) { return common::Quantile(values, 0.5); }

}  // namespace

bool RunSystemBenchmark(const proto::ExperimentConfig& config, int seconds, int repeats,
                        const std::string& security_keys, proto::SystemBenchmark* r, std::string* error) {
  const std::string scratch = (std::filesystem::temp_directory_path() / ("lsnav-bench-" + std::to_string(getpid()))).string();
  const std::atomic<bool> never{false};
  learner::TrainingBudget budget;
  budget.minutes = seconds / 60.0;
  r->set_map(config.simulator().map());
  r->set_seconds_per_run(seconds);
  r->set_repeats(repeats);
  r->set_transport(proto::TransportKind_Name(config.transport().kind()));

  const std::vector<int> actor_counts = {1, 2, 4};
  Samples inprocess;
  std::vector<Samples> distributed(actor_counts.size());
  std::vector<double> latencies, ratios, whole_run_ratios;
  std::vector<double> secure_steady, secure_latencies, secure_ratios;
  // Repeats interleave the configurations, so that a slow spell of this shared machine
  // lands on all of them rather than on one.
  for (int repeat = 0; repeat < repeats; ++repeat) {
    const std::string dir = scratch + "/" + std::to_string(repeat);
    const double cpu_before = SelfCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    proto::TrainingSummary local;
    if (!RunInProcessTraining(config, budget, dir + "/inprocess", never, &local, error)) return false;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    inprocess.env_steps.push_back(local.env_steps_per_s());
    inprocess.steady_env_steps.push_back(local.steady_env_steps_per_s());
    inprocess.sequences.push_back(local.sequences_per_s());
    inprocess.updates.push_back(local.updates_per_s());
    inprocess.learner_cpu.push_back((SelfCpuSeconds() - cpu_before) / wall);

    for (size_t k = 0; k < actor_counts.size(); ++k) {
      DistributedTrainingOptions options;
      options.actors = actor_counts[k];
      options.budget = budget;
      options.out_dir = dir + "/actors_" + std::to_string(actor_counts[k]);
      options.learner_log_to_file = true;
      DistributedTrainingResult run;
      if (!RunDistributedTraining(config, options, never, &run, error)) return false;
      Samples& s = distributed[k];
      s.env_steps.push_back(run.summary.env_steps_per_s());
      s.steady_env_steps.push_back(run.summary.steady_env_steps_per_s());
      s.sequences.push_back(run.summary.sequences_per_s());
      s.updates.push_back(run.summary.updates_per_s());
      s.learner_cpu.push_back(run.learner_cpu_seconds / run.train_seconds);
      double actor_cpu = 0;
      s.per_actor_cpu.emplace_back();
      for (double c : run.actor_cpu_seconds) {
        actor_cpu += c;
        s.per_actor_cpu.back().push_back(c / run.train_seconds);
      }
      s.actors_cpu.push_back(actor_cpu / run.train_seconds);
      if (actor_counts[k] != kHeadlineActors) continue;
      for (const auto& status : run.actors) {
        latencies.insert(latencies.end(), status.weights_latency_ms().begin(), status.weights_latency_ms().end());
      }
      ratios.push_back(s.steady_env_steps.back() / inprocess.steady_env_steps.back());
      whole_run_ratios.push_back(s.env_steps.back() / inprocess.env_steps.back());
    }
    if (security_keys.empty()) continue;
    DistributedTrainingOptions options;
    options.actors = kHeadlineActors;
    options.budget = budget;
    options.out_dir = dir + "/secure";
    options.learner_log_to_file = true;
    options.security_keys = security_keys;
    DistributedTrainingResult run;
    if (!RunDistributedTraining(config, options, never, &run, error)) return false;
    if (run.summary.sequences_per_s() <= 0) {
      *error = "bench system: the secure run moved no sequences (do the keys in " + security_keys +
               " name transport.domain_id " + std::to_string(config.transport().domain_id()) + "? see " +
               options.out_dir + "/learner.log)";
      return false;
    }
    secure_steady.push_back(run.summary.steady_env_steps_per_s());
    for (const auto& status : run.actors) {
      secure_latencies.insert(secure_latencies.end(), status.weights_latency_ms().begin(),
                              status.weights_latency_ms().end());
    }
    const size_t plain = std::find(actor_counts.begin(), actor_counts.end(), kHeadlineActors) - actor_counts.begin();
    secure_ratios.push_back(secure_steady.back() / distributed[plain].steady_env_steps.back());
  }

  r->set_inprocess_env_steps_per_s(Median(inprocess.env_steps));
  r->set_inprocess_steady_env_steps_per_s(Median(inprocess.steady_env_steps));
  r->set_inprocess_sequences_per_s(Median(inprocess.sequences));
  r->set_inprocess_updates_per_s(Median(inprocess.updates));
  r->set_inprocess_cpu_cores(Median(inprocess.learner_cpu));
  for (size_t k = 0; k < actor_counts.size(); ++k) {
    const Samples& s = distributed[k];
    proto::SystemScalingPoint* point = r->add_scaling();
    point->set_actors(actor_counts[k]);
    point->set_env_steps_per_s(Median(s.env_steps));
    point->set_steady_env_steps_per_s(Median(s.steady_env_steps));
    point->set_sequences_per_s(Median(s.sequences));
    point->set_updates_per_s(Median(s.updates));
    point->set_learner_cpu_cores(Median(s.learner_cpu));
    point->set_actors_cpu_cores(Median(s.actors_cpu));
    if (actor_counts[k] != kHeadlineActors) continue;
    r->set_actors(kHeadlineActors);
    r->set_env_steps_per_s(point->env_steps_per_s());
    r->set_steady_env_steps_per_s(point->steady_env_steps_per_s());
    r->set_sequences_per_s(point->sequences_per_s());
    r->set_updates_per_s(point->updates_per_s());
    r->set_learner_cpu_cores(point->learner_cpu_cores());
    for (int a = 0; a < kHeadlineActors; ++a) {
      std::vector<double> cpu;
      for (const auto& repeat : s.per_actor_cpu) cpu.push_back(repeat[a]);
      r->add_actor_cpu_cores(Median(cpu));
    }
  }
  r->set_weights_latency_p50_ms(common::Quantile(latencies, 0.5));
  r->set_weights_latency_p99_ms(common::Quantile(latencies, 0.99));
  r->set_weights_latency_samples(static_cast<int>(latencies.size()));
  for (double ratio : ratios) r->add_dds_over_inprocess_per_repeat(ratio);
  if (!security_keys.empty()) {
    r->set_secure_steady_env_steps_per_s(Median(secure_steady));
    for (double ratio : secure_ratios) r->add_secure_over_plain_per_repeat(ratio);
    r->set_secure_over_plain(Median(secure_ratios));
    r->set_secure_weights_latency_p50_ms(common::Quantile(secure_latencies, 0.5));
    r->set_secure_weights_latency_p99_ms(common::Quantile(secure_latencies, 0.99));
    r->set_secure_weights_latency_samples(static_cast<int>(secure_latencies.size()));
  }
  r->set_dds_over_inprocess(Median(ratios));
  r->set_dds_over_inprocess_whole_run(Median(whole_run_ratios));
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  return true;
}

}  // namespace lsnav::cli::launch
