#include "cli/launch/distributed_training.h"

#include <google/protobuf/text_format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "cli/launch/actor_reports.h"
#include "cli/launch/child_process.h"
#include "cli/launch/notify_pipe.h"
#include "common/cli/json_output.h"
#include "common/config/security_keys.h"
#include "common/io/output_file.h"

namespace lsnav::cli::launch {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kActorStopSeconds = 10;
constexpr double kLearnerStopSeconds = 60;
constexpr auto kSupervisionPeriod = std::chrono::milliseconds(100);

std::string ThisLaunchsExperiment(const std::string& id) {
  char host[64] = "host";
  gethostname(host, sizeof(host) - 1);
  // Within the 64 characters an experiment id may have.
  const std::string suffix = "-" + std::string(host).substr(0, 20) + "-" + std::to_string(getpid());
  return id.substr(0, 64 - suffix.size()) + suffix;
}

}  // namespace

std::string WriteLaunchConfig(const proto::ExperimentConfig& base, const std::string& dir,
                              proto::ExperimentConfig* launched, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    *error = dir + ": cannot create run directory (" + ec.message() + ")";
    return "";
  }
  *launched = base;
  launched->set_experiment_id(ThisLaunchsExperiment(base.experiment_id()));
  std::string text;
  google::protobuf::TextFormat::PrintToString(*launched, &text);
  const std::string path = dir + "/config.textproto";
  return common::WriteFileAtomically(path, text, error) ? path : "";
}

bool RunDistributedTraining(const proto::ExperimentConfig& base, const DistributedTrainingOptions& options,
                            const std::atomic<bool>& stop, DistributedTrainingResult* result, std::string* error) {
  const std::string dir = options.out_dir;
  proto::ExperimentConfig config;
  const std::string config_path = WriteLaunchConfig(base, dir, &config, error);
  if (config_path.empty()) return false;

  const auto start = Clock::now();
  std::vector<std::string> learner_args = {SiblingBinary("lsnav-learner"), "--config", config_path, "--out", dir,
                                           "--minutes", std::to_string(options.budget.minutes), "--drain-timeout",
                                           std::to_string(kLearnerStopSeconds)};
  if (options.budget.max_updates > 0) learner_args.insert(learner_args.end(), {"--updates", std::to_string(options.budget.max_updates)});
  if (options.budget.target_success_rate > 0) {
    learner_args.insert(learner_args.end(), {"--target-success", std::to_string(options.budget.target_success_rate)});
  }
  auto learner_state = NotifyPipe::Create(error);
  if (learner_state == nullptr) return false;
  learner_args.insert(learner_args.end(), {"--notify-fd", "3"});
  // Each role gets its own DDS Security credentials when the launch has keys.
  auto add_credentials = [&](const std::string& role, std::vector<std::string>* args) {
    if (options.security_keys.empty()) return;
    for (const auto& flag : common::SecurityOverrides(common::SecurityKeys(options.security_keys, role))) {
      args->push_back(flag);
    }
  };
  add_credentials("learner", &learner_args);
  auto learner = ChildProcess::Spawn("learner", learner_args, options.learner_log_to_file ? dir + "/learner.log" : "",
                                     error, learner_state->write_fd());
  if (learner == nullptr) return false;
  learner_state->CloseWriteEnd();
  std::vector<std::unique_ptr<ChildProcess>> actors;
  for (int i = 0; i < options.actors; ++i) {
    std::vector<std::string> actor_args = {SiblingBinary("lsnav-actor"), "--config", config_path, "--actor-id",
                                           std::to_string(i), "--num-actors", std::to_string(options.actors),
                                           "--status", dir + "/actor_" + std::to_string(i) + ".json"};
    add_credentials("actor", &actor_args);
    auto actor = ChildProcess::Spawn("actor " + std::to_string(i), actor_args,
                                     dir + "/actor_" + std::to_string(i) + ".log", error);
    if (actor == nullptr) return false;
    actors.push_back(std::move(actor));
  }
  spdlog::info("experiment {}: learner (pid {}) and {} actors on domain {}; run directory {}", config.experiment_id(),
               learner->pid(), options.actors, config.transport().domain_id(), dir);

  // Until the learner stops training: its budget, a signal, or a child's death.
  bool failed = false;
  std::vector<bool> reported(actors.size(), false);
  while (true) {
    // The learner says when it stops training; children and signals are looked at in between.
    std::string state;
    if (learner_state->NextLine(kSupervisionPeriod, &state) && (state == "DRAINING" || state == "DONE")) break;
    if (learner_state->ended()) learner->WaitFor(0.1);  // it is exiting: reap it below, without spinning
    if (stop) {
      spdlog::info("stopping: forwarding the signal to the learner and the actors");
      learner->Signal(SIGTERM);
      break;
    }
    if (!learner->Running()) {
      spdlog::error("the learner {}; see above", learner->DescribeExit());
      failed = true;
      break;
    }
    int alive = 0;
    for (size_t i = 0; i < actors.size(); ++i) {
      if (actors[i]->Running()) {
        ++alive;
      } else if (!reported[i]) {
        spdlog::error("{} {}; see {}/actor_{}.log", actors[i]->name(), actors[i]->DescribeExit(), dir, i);
        reported[i] = true;
      }
    }
    if (alive == 0) {
      spdlog::error("every actor has exited; stopping the learner");
      learner->Signal(SIGTERM);
      failed = true;
      break;
    }
  }
  result->train_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // Actors first: each waits for the learner to acknowledge its last sequences.
  for (auto& actor : actors) actor->Signal(SIGTERM);
  for (size_t i = 0; i < actors.size(); ++i) {
    if (!actors[i]->WaitFor(kActorStopSeconds)) {
      actors[i]->Signal(SIGKILL);
      actors[i]->WaitFor(5);
    }
    if (!reported[i]) spdlog::info("{} {}", actors[i]->name(), actors[i]->DescribeExit());
    result->actor_cpu_seconds.push_back(actors[i]->cpu_seconds());
  }
  learner->Signal(SIGTERM);  // ends its drain
  if (!learner->WaitFor(kLearnerStopSeconds)) {
    learner->Signal(SIGKILL);
    learner->WaitFor(5);
  }
  spdlog::info("learner {}", learner->DescribeExit());
  result->learner_cpu_seconds = learner->cpu_seconds();
  if (!learner->exited_cleanly() || !common::ReadJsonFile(dir + "/summary.json", &result->summary)) {
    *error = "lsnav train: the learner " + learner->DescribeExit() + " without a summary.json in " + dir;
    return false;
  }

  for (int i = 0; i < options.actors; ++i) {
    proto::ActorStatus status;
    if (!common::ReadJsonFile(dir + "/actor_" + std::to_string(i) + ".json", &status)) status.set_actor_id(i);
    result->actors.push_back(status);
  }
  AddActorReports(result->actors, &result->summary);
  if (!common::WriteJsonFile(dir + "/summary.json", result->summary, error)) return false;
  if (failed) *error = "lsnav train: a process failed; see the messages above";
  return !failed;
}

}  // namespace lsnav::cli::launch
