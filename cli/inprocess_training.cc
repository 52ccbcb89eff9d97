#include "cli/inprocess_training.h"

#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "actors/actor/env_runner.h"
#include "actors/actor/exploration.h"
#include "actors/sim/trajectory_file.h"
#include "cli/output_file.h"
#include "common/cli/json_output.h"
#include "common/plot/line_chart.h"
#include "learner/replay/recurrent_replay.h"
#include "learner/trainer.h"

namespace lsnav::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kWait = std::chrono::milliseconds(100);
constexpr int kWindow = 100;             // episodes in the moving rates
constexpr int kTrajectoryEvery = 10;     // episodes between saved trajectories
constexpr double kProgressPeriod = 5.0;  // seconds

// The newest weights, handed from the training thread to the environment thread.
class WeightsMailbox {
 public:
  void Publish(uint64_t version, std::vector<float> weights) {
    std::lock_guard<std::mutex> lock(mutex_);
    version_ = version;
    weights_ = std::move(weights);
  }
  // Copies the weights out if they are newer than `version`.
  bool Fetch(uint64_t* version, std::vector<float>* weights, bool have_any) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (weights_.empty() || (have_any && version_ <= *version)) return false;
    *version = version_;
    *weights = weights_;
    return true;
  }

 private:
  std::mutex mutex_;
  uint64_t version_ = 0;
  std::vector<float> weights_;
};

// Outcomes of the last kWindow episodes.
class MovingOutcomes {
 public:
  void Add(proto::Outcome outcome) {
    std::lock_guard<std::mutex> lock(mutex_);
    window_.push_back(outcome);
    if (window_.size() > kWindow) window_.pop_front();
    ++episodes_;
  }
  double Rate(proto::Outcome outcome) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (window_.empty()) return 0;
    return static_cast<double>(std::count(window_.begin(), window_.end(), outcome)) / window_.size();
  }
  bool Full() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return window_.size() >= kWindow;
  }
  int64_t episodes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return episodes_;
  }

 private:
  mutable std::mutex mutex_;
  std::deque<proto::Outcome> window_;
  int64_t episodes_ = 0;
};

}  // namespace

bool RunInProcessTraining(const proto::ExperimentConfig& config, const TrainingBudget& budget,
                          const std::string& out_dir, const std::atomic<bool>& stop,
                          proto::TrainingSummary* summary, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    *error = out_dir + ": cannot create run directory (" + ec.message() + ")";
    return false;
  }
  std::string config_text;
  google::protobuf::TextFormat::PrintToString(config, &config_text);
  if (!WriteFileAtomically(out_dir + "/config.textproto", config_text, error)) return false;
  const auto map = actors::env::NavMap::Load(config.simulator().map(), config, error);
  if (map == nullptr) return false;

  learner::RecurrentReplay replay(config.replay(), config.seed());
  learner::Trainer trainer(config, config.seed());
  WeightsMailbox mailbox;
  mailbox.Publish(0, trainer.OnlineWeights());
  MovingOutcomes outcomes;
  std::atomic<bool> done{false};
  std::atomic<int64_t> env_steps{0}, updates{0};
  std::ofstream episodes_file(out_dir + "/episodes.jsonl");
  std::ofstream progress(out_dir + "/progress.csv");
  progress << "seconds,episodes,env_steps,updates,success_rate_last_100,lost_rate_last_100\n";
  actors::sim::TrajectoryWriter trajectories(out_dir + "/trajectories.jsonl");
  const auto start = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  double seconds_to_90 = -1;
  std::vector<double> curve_seconds, curve_success, curve_lost;

  std::vector<double> epsilons;
  for (int i = 0; i < config.actor().num_envs(); ++i) {
    epsilons.push_back(actors::LadderEpsilon(config.actor().epsilon(), config.actor().epsilon_alpha(), i,
                                             config.actor().num_envs()));
  }
  std::thread environments([&] {
    actors::EnvRunner runner(
        config, map, epsilons, 0, config.seed(),
        [&](common::Sequence&& sequence) {
          while (!done && !replay.Insert(sequence, kWait)) {
          }
        },
        [&](const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) {
          outcomes.Add(record.outcome());
          proto::EpisodeRecord stamped = record;
          stamped.set_wall_seconds(seconds());
          episodes_file << common::ToJson(stamped) << '\n';
          if (outcomes.episodes() % kTrajectoryEvery == 0) trajectories.Append(trajectory);
        });
    uint64_t version = 0;
    std::vector<float> weights;
    bool have = false;
    while (!done) {
      if (mailbox.Fetch(&version, &weights, have)) {
        runner.SetWeights(version, weights);
        have = true;
      }
      runner.Step();
      env_steps = runner.env_steps();
    }
  });
  std::thread learning([&] {
    std::vector<learner::SampledSequence> batch;
    std::vector<double> priorities;
    std::vector<int64_t> keys;
    while (!done) {
      if (!replay.Sample(config.learner().batch_size(), kWait, &batch)) continue;
      trainer.Update(batch, &priorities);
      keys.clear();
      for (const auto& s : batch) keys.push_back(s.key);
      replay.UpdatePriorities(keys, priorities);
      updates = trainer.updates();
      if (trainer.updates() % config.learner().publish_weights_every() == 0) {
        mailbox.Publish(trainer.updates(), trainer.OnlineWeights());
      }
    }
  });

  double next_progress = kProgressPeriod;
  while (!stop) {
    std::this_thread::sleep_for(kWait);
    const double now = seconds();
    const double success = outcomes.Rate(proto::SUCCESS);
    if (now >= next_progress) {
      next_progress += kProgressPeriod;
      spdlog::info("{:6.0f}s  updates {:6d} ({:4.1f}/s)  env steps {:8d} ({:5.0f}/s)  episodes {:5d}  success {:5.1f}%  "
                   "lost {:5.1f}%  collision {:5.1f}%  epsilon {:.3f}-{:.4f}  replay {}",
                   now, updates.load(), updates / now, env_steps.load(), env_steps / now, outcomes.episodes(),
                   100 * success, 100 * outcomes.Rate(proto::LOST), 100 * outcomes.Rate(proto::COLLISION),
                   epsilons.front(), epsilons.back(), replay.size());
      progress << now << ',' << outcomes.episodes() << ',' << env_steps << ',' << updates << ',' << success << ','
               << outcomes.Rate(proto::LOST) << std::endl;
      curve_seconds.push_back(now);
      curve_success.push_back(success);
      curve_lost.push_back(outcomes.Rate(proto::LOST));
    }
    if (now >= budget.minutes * 60) break;
    if (budget.max_updates > 0 && updates >= budget.max_updates) break;
    if (budget.target_success_rate > 0 && outcomes.Full() && success >= budget.target_success_rate) break;
  }
  done = true;
  replay.Close();
  environments.join();
  learning.join();
  episodes_file.flush();

  if (!trainer.Save(out_dir + "/checkpoint.pt", error)) return false;
  // The summary's rates come from the written records, not the in-memory window.
  std::ifstream records(out_dir + "/episodes.jsonl");
  std::deque<proto::Outcome> last;
  int64_t episodes = 0;
  double best = 0;
  auto rate = [&](proto::Outcome o) {
    return last.empty() ? 0.0 : static_cast<double>(std::count(last.begin(), last.end(), o)) / last.size();
  };
  for (std::string line; std::getline(records, line);) {
    proto::EpisodeRecord record;
    if (!google::protobuf::util::JsonStringToMessage(line, &record).ok()) continue;
    last.push_back(record.outcome());
    if (last.size() > kWindow) last.pop_front();
    ++episodes;
    if (last.size() < kWindow) continue;
    best = std::max(best, rate(proto::SUCCESS));
    if (seconds_to_90 < 0 && rate(proto::SUCCESS) >= 0.9) seconds_to_90 = record.wall_seconds();
  }
  const double wall = seconds();
  summary->set_experiment_id(config.experiment_id());
  summary->set_map(map->map().name());
  summary->set_episodes(episodes);
  summary->set_success_rate_last_100(rate(proto::SUCCESS));
  summary->set_lost_rate_last_100(rate(proto::LOST));
  summary->set_collision_rate_last_100(rate(proto::COLLISION));
  summary->set_env_steps(env_steps);
  summary->set_updates(updates);
  summary->set_wall_seconds(wall);
  summary->set_env_steps_per_s(env_steps / wall);
  summary->set_updates_per_s(updates / wall);
  summary->set_seconds_to_90_percent(seconds_to_90);
  summary->set_best_success_rate_last_100(best);
  summary->set_weights_version_final(trainer.updates());
  common::LineChart curve("rate over the last 100 episodes", "seconds");
  curve.AddSeries("success", curve_seconds, curve_success, "#2e9e44");
  curve.AddSeries("lost", curve_seconds, curve_lost, "#d62728");
  curve.AddHorizontal("90%", 0.9, "#000000");
  if (!WriteFileAtomically(out_dir + "/curve.svg",
                           common::StackCharts({&curve}, "lsnav train --inprocess on " + map->map().name()), error)) {
    return false;
  }
  return WriteFileAtomically(out_dir + "/summary.json", common::ToJson(*summary) + "\n", error);
}

}  // namespace lsnav::cli
