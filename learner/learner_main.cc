// lsnav-learner: trains the LSTM-DQN from actors' sequences and broadcasts weights.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/cli/command_line.h"
#include "common/cli/json_output.h"
#include "common/logging/process_logger.h"
#include "learner/allocator_tuning.h"
#include "learner/distributed_learner.h"

namespace {

// The first signal ends training, the next one ends the drain (see DistributedLearner).
std::atomic<int> g_signals{0};
void OnSignal(int) { ++g_signals; }

}  // namespace

int main(int argc, char** argv) {
  lsnav::learner::KeepFreedTensorMemoryInTheHeap();
  CLI::App app("lsnav-learner: trains the LSTM-DQN from the actors' sequences and "
               "broadcasts weights over Fast DDS",
               "lsnav-learner");
  lsnav::common::ConfigFlags config_flags;
  config_flags.AddTo(&app);
  std::string log_level = "info";
  lsnav::common::AddLogLevelFlag(&app, &log_level);
  std::string out = "runs/latest", resume;
  lsnav::learner::TrainingBudget budget;
  double drain_timeout = 10;
  int notify_fd = -1;
  app.add_option("--out", out, "run directory")->capture_default_str();
  app.add_option("--resume", resume, "continue the run in this directory from its checkpoint.pt");
  app.add_option("--minutes", budget.minutes, "wall-clock budget")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--updates", budget.max_updates, "stop after this many updates (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--target-success", budget.target_success_rate, "stop once the last-100 success rate reaches this")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--drain-timeout", drain_timeout, "seconds to keep taking sequences after training stops")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--notify-fd", notify_fd, "write each change of state (DRAINING, DONE) as a line to this descriptor")
      ->check(CLI::NonNegativeNumber);
  const int parse_code = lsnav::common::ParseCommandLine(&app, argc, argv);
  if (parse_code >= 0) return parse_code;

  lsnav::common::InitProcessLogger("lsnav-learner", log_level);
  lsnav::proto::ExperimentConfig config;
  std::string error;
  if (!config_flags.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (!resume.empty()) {
    if (!std::filesystem::exists(resume + "/checkpoint.pt")) {
      std::fprintf(stderr, "--resume: %s/checkpoint.pt does not exist\n", resume.c_str());
      return 1;
    }
    out = resume;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  auto learner = lsnav::learner::DistributedLearner::Create(config, out, !resume.empty(), &error);
  lsnav::proto::TrainingSummary summary;
  // A launcher waits on this instead of reading status.json.
  auto notify = [notify_fd](lsnav::proto::LearnerStatus::State state) {
    if (notify_fd < 0) return;
    const std::string line = lsnav::proto::LearnerStatus::State_Name(state) + "\n";
    if (::write(notify_fd, line.data(), line.size()) < 0) spdlog::warn("--notify-fd {}: {}", notify_fd, std::strerror(errno));
  };
  if (learner == nullptr || !learner->Run(budget, g_signals, drain_timeout, notify, &summary, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("%s\n", lsnav::common::ToJson(summary).c_str());
  return 0;
}
