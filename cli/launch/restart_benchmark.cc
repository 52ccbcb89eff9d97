#include "cli/launch/restart_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "cli/launch/child_process.h"
#include "cli/launch/distributed_training.h"
#include "common/cli/json_output.h"
#include "common/math/statistics.h"
#include "common/math/wall_clock.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli::launch {
namespace {

constexpr int kVictim = 1;  // actor 0 keeps acting throughout, as a fleet's other actors do
constexpr double kWarmUpSeconds = 120;  // discovery and the first updates, on a loaded VM
constexpr double kRestartTimeoutSeconds = 30;
constexpr auto kPoll = std::chrono::milliseconds(10);
constexpr int kMaxRestarts = 100;  // each takes a few seconds; the learner's budget is sized by it

// Polls `done` until it holds or `seconds` pass.
bool Await(const std::function<bool()>& done, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(kPoll);
  }
  return true;
}

// The processes of one benchmark, in its scratch directory; stopped (actors first) and
// reaped when it goes.
class Fleet {
 public:
  explicit Fleet(std::string dir) : dir_(std::move(dir)) {}
  ~Fleet() {
    for (auto& actor : actors_) {
      if (actor != nullptr) actor->Signal(SIGTERM);
    }
    for (auto& actor : actors_) {
      if (actor != nullptr && !actor->WaitFor(10)) actor->Signal(SIGKILL);
    }
    if (learner_ != nullptr) {
      learner_->Signal(SIGTERM);
      if (!learner_->WaitFor(30)) learner_->Signal(SIGKILL);
    }
  }

  bool StartLearner(const std::string& config_path, double minutes, std::string* error) {
    learner_ = ChildProcess::Spawn("learner",
                                   {SiblingBinary("lsnav-learner"), "--config", config_path, "--out", dir_, "--minutes",
                                    std::to_string(minutes), "--drain-timeout", "2"},
                                   dir_ + "/learner.log", error);
    return learner_ != nullptr;
  }
  bool StartActor(const std::string& config_path, int id, std::string* error) {
    if (actors_.size() <= static_cast<size_t>(id)) actors_.resize(id + 1);
    std::error_code ignored;  // none there yet, or the killed one's
    std::filesystem::remove(StatusPath(id), ignored);
    actors_[id] = ChildProcess::Spawn("actor " + std::to_string(id),
                                      {SiblingBinary("lsnav-actor"), "--config", config_path, "--actor-id",
                                       std::to_string(id), "--num-actors", "2", "--status", StatusPath(id)},
                                      dir_ + "/actor_" + std::to_string(id) + ".log", error);
    return actors_[id] != nullptr;
  }
  void KillActor(int id) {
    actors_[id]->Signal(SIGKILL);
    actors_[id]->WaitFor(5);
  }

  proto::ActorStatus Actor(int id) const {
    proto::ActorStatus status;
    common::ReadJsonFile(StatusPath(id), &status);
    return status;
  }
  proto::LearnerStatus Learner() const {
    proto::LearnerStatus status;
    common::ReadJsonFile(dir_ + "/status.json", &status);
    return status;
  }
  // A child that has died, named, or empty.
  std::string Dead() {
    if (!learner_->Running()) return "the learner " + learner_->DescribeExit() + " (see " + dir_ + "/learner.log)";
    for (size_t i = 0; i < actors_.size(); ++i) {
      if (!actors_[i]->Running()) {
        return "actor " + std::to_string(i) + " " + actors_[i]->DescribeExit() + " (see " + dir_ + "/actor_" +
               std::to_string(i) + ".log)";
      }
    }
    return "";
  }

 private:
  std::string StatusPath(int id) const { return dir_ + "/actor_" + std::to_string(id) + ".json"; }

  std::string dir_;
  std::unique_ptr<ChildProcess> learner_;
  std::vector<std::unique_ptr<ChildProcess>> actors_;
};

}  // namespace

bool RunRestartBenchmark(const proto::ExperimentConfig& base, int restarts, proto::RestartBenchmark* r,
                         std::string* error) {
  if (restarts < 1 || restarts > kMaxRestarts) {
    *error = "bench restart: --restarts wants 1 to " + std::to_string(kMaxRestarts) + ", got " + std::to_string(restarts);
    return false;
  }
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("lsnav-bench-restart-" + std::to_string(getpid()))).string();
  proto::ExperimentConfig config;
  const std::string config_path = WriteLaunchConfig(base, dir, &config, error);
  if (config_path.empty()) return false;

  std::vector<double> restart_seconds, ready_seconds;
  {
    Fleet fleet(dir);
    // Enough budget for the warm-up and every restart at its timeout; stopped long before.
    const double minutes = (kWarmUpSeconds + restarts * (kRestartTimeoutSeconds + 10)) / 60;
    if (!fleet.StartLearner(config_path, minutes, error) || !fleet.StartActor(config_path, 0, error) ||
        !fleet.StartActor(config_path, kVictim, error)) {
      return false;
    }
    std::string dead;
    const auto alive = [&] { return (dead = fleet.Dead()).empty(); };
    if (!Await([&] { return !alive() || (fleet.Learner().updates() > 50 && fleet.Actor(kVictim).weights_applied() > 0); },
               kWarmUpSeconds) ||
        !dead.empty()) {
      *error = "bench restart: " + (dead.empty() ? "no learner updates and weights at actor 1 within " +
                                                       std::to_string(static_cast<int>(kWarmUpSeconds)) + " s (see " +
                                                       dir + "/learner.log)"
                                                 : dead);
      return false;
    }
    uint64_t last_version = fleet.Actor(kVictim).weights_version();
    for (int k = 0; k < restarts; ++k) {
      // Newer weights than the last restart acted with, so that each restart shows it
      // gets the learner's current ones rather than what it had.
      if (!Await([&] { return !alive() || fleet.Learner().weights_version() > last_version; }, kRestartTimeoutSeconds) ||
          !dead.empty()) {
        *error = "bench restart: " + (dead.empty() ? "the learner published no newer weights" : dead);
        return false;
      }
      fleet.KillActor(kVictim);
      const proto::LearnerStatus at_kill = fleet.Learner();
      const double spawned = common::WallClockSeconds();
      if (!fleet.StartActor(config_path, kVictim, error)) return false;
      if (!Await([&] { return !alive() || fleet.Actor(kVictim).weights_applied() > 0; }, kRestartTimeoutSeconds) ||
          !dead.empty()) {
        *error = "bench restart: " + (dead.empty() ? "restart " + std::to_string(k + 1) + " was not acting within " +
                                                         std::to_string(static_cast<int>(kRestartTimeoutSeconds)) +
                                                         " s (see " + dir + "/actor_1.log)"
                                                   : dead);
        return false;
      }
      const proto::ActorStatus restarted = fleet.Actor(kVictim);
      restart_seconds.push_back(restarted.weights_applied_at() - spawned);
      ready_seconds.push_back(restarted.ready_at() - spawned);
      r->add_restart_seconds_each(restart_seconds.back());
      if (restarted.weights_version() < at_kill.weights_version()) r->set_stale_restarts(r->stale_restarts() + 1);
      // Up to the learner's next status (rewritten each second) after the restart acted.
      const double acted = fleet.Learner().wall_seconds();
      Await([&] { return fleet.Learner().wall_seconds() > acted; }, 3);
      r->set_updates_while_restarting(r->updates_while_restarting() + fleet.Learner().updates() - at_kill.updates());
      last_version = restarted.weights_version();
    }
  }
  r->set_map(config.simulator().map());
  r->set_restarts(restarts);
  r->set_restart_seconds(common::Quantile(restart_seconds, 0.5));
  r->set_restart_seconds_max(*std::max_element(restart_seconds.begin(), restart_seconds.end()));
  r->set_ready_seconds(common::Quantile(ready_seconds, 0.5));
  std::error_code ignored;  // a scratch directory left behind is only disk
  std::filesystem::remove_all(dir, ignored);
  return true;
}

}  // namespace lsnav::cli::launch
