#include "learner/training_run.h"

#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "common/cli/json_output.h"
#include "common/io/output_file.h"
#include "common/plot/line_chart.h"
#include "learner/replay/recurrent_replay.h"
#include "learner/trainer.h"

namespace lsnav::learner {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kWait = std::chrono::milliseconds(100);
constexpr size_t kWindow = 100;          // episodes in the moving rates
constexpr double kProgressPeriod = 5.0;  // seconds

// Outcomes of the last kWindow episodes.
class OutcomeWindow {
 public:
  void Add(proto::Outcome outcome) {
    window_.push_back(outcome);
    if (window_.size() > kWindow) window_.pop_front();
  }
  double Rate(proto::Outcome outcome) const {
    if (window_.empty()) return 0;
    return static_cast<double>(std::count(window_.begin(), window_.end(), outcome)) / window_.size();
  }
  bool Full() const { return window_.size() >= kWindow; }

 private:
  std::deque<proto::Outcome> window_;
};

}  // namespace

struct TrainingRun::State {
  State(const proto::ExperimentConfig& c) : config(c), replay(c.replay(), c.seed()), trainer(c, c.seed()) {}

  const proto::ExperimentConfig config;
  std::string out_dir;
  WeightsSink weights;
  RecurrentReplay replay;
  Trainer trainer;  // touched only by the training thread once it runs
  std::thread training;
  std::atomic<bool> stopped{false};
  std::atomic<int64_t> updates{0};
  std::atomic<uint64_t> weights_version{0};
  std::atomic<int64_t> starved_ns{0};  // the training thread waiting for data
  std::atomic<int64_t> skipped_updates{0};
  std::atomic<int64_t> weights_withheld{0};
  int64_t resumed_from = 0;
  std::atomic<double> first_update_seconds{-1};  // this session's, on Seconds()' clock
  double clock_offset = 0;  // a resumed run's clock continues from its last record
  Clock::time_point start = Clock::now();

  mutable std::mutex records_mutex;  // guards the episode state below
  std::ofstream episodes_file;
  OutcomeWindow window;
  int64_t episodes = 0;

  std::ofstream progress;
  std::vector<double> curve_seconds, curve_success, curve_lost;

  double Seconds() const { return clock_offset + std::chrono::duration<double>(Clock::now() - start).count(); }
};

TrainingRun::TrainingRun(std::unique_ptr<State> state) : s_(std::move(state)) {}

TrainingRun::~TrainingRun() { Stop(); }

std::unique_ptr<TrainingRun> TrainingRun::Open(const proto::ExperimentConfig& config, const std::string& out_dir,
                                               bool resume, WeightsSink weights, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    *error = out_dir + ": cannot create run directory (" + ec.message() + ")";
    return nullptr;
  }
  auto state = std::make_unique<State>(config);
  state->out_dir = out_dir;
  state->weights = std::move(weights);
  const std::string episodes_path = out_dir + "/episodes.jsonl";
  if (resume) {
    if (!state->trainer.Load(out_dir + "/checkpoint.pt", error)) return nullptr;
    state->resumed_from = state->trainer.updates();
    std::ifstream records(episodes_path);
    for (std::string line; std::getline(records, line);) {
      proto::EpisodeRecord record;
      if (!google::protobuf::util::JsonStringToMessage(line, &record).ok()) continue;  // a line cut by the kill
      state->window.Add(record.outcome());
      state->clock_offset = std::max(state->clock_offset, record.wall_seconds());
      ++state->episodes;
    }
  }
  std::string config_text;
  google::protobuf::TextFormat::PrintToString(config, &config_text);
  if (!common::WriteFileAtomically(out_dir + "/config.textproto", config_text, error)) return nullptr;
  const auto mode = resume ? std::ios::app : std::ios::trunc;
  state->episodes_file.open(episodes_path, mode);
  const bool new_progress = !resume || !std::filesystem::exists(out_dir + "/progress.csv");
  state->progress.open(out_dir + "/progress.csv", mode);
  if (!state->episodes_file || !state->progress) {
    *error = out_dir + ": cannot write the run's records";
    return nullptr;
  }
  if (new_progress) state->progress << "seconds,episodes,updates,success_rate_last_100,lost_rate_last_100\n";
  state->updates = state->trainer.updates();
  state->weights_version = state->trainer.updates();
  return std::unique_ptr<TrainingRun>(new TrainingRun(std::move(state)));
}

void TrainingRun::Start() {
  s_->start = Clock::now();
  Broadcast();
  s_->training = std::thread([this] { Train(); });
}

bool TrainingRun::Broadcast() {
  const std::vector<float> weights = s_->trainer.OnlineWeights();
  if (!std::all_of(weights.begin(), weights.end(), [](float w) { return std::isfinite(w); })) {
    // Actors refuse them too; a learner that got here must not overwrite their policy.
    if (s_->weights_withheld++ == 0) spdlog::error("the online weights are not finite: not broadcasting them");
    return false;
  }
  if (s_->weights) s_->weights(s_->trainer.updates(), weights);
  s_->weights_version = s_->trainer.updates();
  return true;
}

void TrainingRun::Train() {
  const auto& learner = s_->config.learner();
  std::vector<SampledSequence> batch;
  std::vector<double> priorities;
  std::vector<int64_t> keys;
  auto last_checkpoint = Clock::now();
  while (!s_->stopped) {
    const auto asked = Clock::now();
    const bool sampled = s_->replay.Sample(learner.batch_size(), kWait, &batch);
    s_->starved_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - asked).count();
    if (!sampled) continue;
    if (!s_->trainer.Update(batch, &priorities).applied) {
      if (s_->skipped_updates++ == 0) spdlog::warn("a batch with a non-finite loss or gradient was skipped");
      continue;
    }
    keys.clear();
    for (const auto& sampled : batch) keys.push_back(sampled.key);
    s_->replay.UpdatePriorities(keys, priorities);
    s_->updates = s_->trainer.updates();
    if (s_->first_update_seconds < 0) s_->first_update_seconds = s_->Seconds();
    const bool finite = s_->trainer.updates() % learner.publish_weights_every() != 0 || Broadcast();
    if (finite && std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= learner.checkpoint_period_s()) {
      std::string error;
      if (!s_->trainer.Save(s_->out_dir + "/checkpoint.pt", &error)) spdlog::error("{}", error);
      last_checkpoint = Clock::now();
    }
  }
}

bool TrainingRun::Insert(const common::Sequence& sequence, std::chrono::milliseconds timeout) {
  return s_->replay.Insert(sequence, timeout);
}

void TrainingRun::AddEpisode(const proto::EpisodeRecord& record) {
  proto::EpisodeRecord stamped = record;
  std::lock_guard<std::mutex> lock(s_->records_mutex);
  stamped.set_wall_seconds(s_->Seconds());
  s_->episodes_file << common::ToJson(stamped) << '\n';
  s_->window.Add(record.outcome());
  ++s_->episodes;
}

void TrainingRun::RunUntil(const TrainingBudget& budget, const std::atomic<bool>& stop,
                           const std::function<std::string()>& extra) {
  const double begin = s_->Seconds();
  double next_progress = begin + kProgressPeriod;
  while (!stop) {
    std::this_thread::sleep_for(kWait);
    const double now = s_->Seconds();
    double success, lost, collision;
    bool full;
    int64_t episodes;
    {
      std::lock_guard<std::mutex> lock(s_->records_mutex);
      success = s_->window.Rate(proto::SUCCESS);
      lost = s_->window.Rate(proto::LOST);
      collision = s_->window.Rate(proto::COLLISION);
      full = s_->window.Full();
      episodes = s_->episodes;
      s_->episodes_file.flush();  // a killed learner keeps its records
    }
    if (now >= next_progress) {
      next_progress += kProgressPeriod;
      const double run = now - begin;
      const int64_t new_updates = s_->updates - s_->resumed_from;
      spdlog::info("{:6.0f}s  updates {:6d} ({:4.1f}/s, waiting {:2.0f}%)  episodes {:5d}  success {:5.1f}%  "
                   "lost {:5.1f}%  collision {:5.1f}%  replay {}{}",
                   now, s_->updates.load(), new_updates / run, 100 * s_->starved_ns * 1e-9 / run, episodes,
                   100 * success, 100 * lost, 100 * collision, s_->replay.size(), extra ? "  " + extra() : "");
      s_->progress << now << ',' << episodes << ',' << s_->updates << ',' << success << ',' << lost << std::endl;
      s_->curve_seconds.push_back(now);
      s_->curve_success.push_back(success);
      s_->curve_lost.push_back(lost);
    }
    if (now - begin >= budget.minutes * 60) break;
    if (budget.max_updates > 0 && s_->updates >= budget.max_updates) break;
    if (budget.target_success_rate > 0 && full && success >= budget.target_success_rate) break;
  }
}

void TrainingRun::Stop() {
  s_->stopped = true;
  s_->replay.Close();
  if (s_->training.joinable()) s_->training.join();
}

bool TrainingRun::Finish(proto::TrainingSummary* summary, std::string* error) {
  Stop();
  {
    std::lock_guard<std::mutex> lock(s_->records_mutex);
    s_->episodes_file.flush();
  }
  if (!s_->trainer.Save(s_->out_dir + "/checkpoint.pt", error)) return false;
  // The rates come from the written records, not the in-memory window.
  std::ifstream records(s_->out_dir + "/episodes.jsonl");
  OutcomeWindow last;
  const double first_update = s_->first_update_seconds;
  int64_t episodes = 0, episode_steps = 0, steady_steps = 0;
  double best = 0, seconds_to_90 = -1;
  std::string map;
  for (std::string line; std::getline(records, line);) {
    proto::EpisodeRecord record;
    if (!google::protobuf::util::JsonStringToMessage(line, &record).ok()) continue;
    last.Add(record.outcome());
    ++episodes;
    episode_steps += record.steps();
    if (first_update >= 0 && record.wall_seconds() >= first_update) steady_steps += record.steps();
    map = record.map();
    if (!last.Full()) continue;
    best = std::max(best, last.Rate(proto::SUCCESS));
    if (seconds_to_90 < 0 && last.Rate(proto::SUCCESS) >= 0.9) seconds_to_90 = record.wall_seconds();
  }
  const double wall = s_->Seconds();
  summary->set_experiment_id(s_->config.experiment_id());
  summary->set_map(map.empty() ? s_->config.simulator().map() : map);
  summary->set_episodes(episodes);
  summary->set_success_rate_last_100(last.Rate(proto::SUCCESS));
  summary->set_lost_rate_last_100(last.Rate(proto::LOST));
  summary->set_collision_rate_last_100(last.Rate(proto::COLLISION));
  summary->set_env_steps(episode_steps);  // finished episodes; callers that count every step replace it
  summary->set_updates(s_->trainer.updates());
  summary->set_wall_seconds(wall);
  summary->set_env_steps_per_s(episode_steps / wall);
  summary->set_updates_per_s((s_->trainer.updates() - s_->resumed_from) / (wall - s_->clock_offset));
  if (first_update >= 0 && wall > first_update) {
    const double training = wall - first_update;
    summary->set_training_seconds(training);
    summary->set_steady_env_steps_per_s(steady_steps / training);
    summary->set_steady_updates_per_s((s_->trainer.updates() - s_->resumed_from - 1) / training);
  }
  summary->set_seconds_to_90_percent(seconds_to_90);
  summary->set_best_success_rate_last_100(best);
  summary->set_weights_version_final(s_->weights_version);
  summary->set_resumed_from_update(s_->resumed_from);
  summary->set_skipped_updates(s_->skipped_updates);
  summary->set_weights_withheld(s_->weights_withheld);
  common::LineChart curve("rate over the last 100 episodes", "seconds");
  curve.AddSeries("success", s_->curve_seconds, s_->curve_success, "#2e9e44");
  curve.AddSeries("lost", s_->curve_seconds, s_->curve_lost, "#d62728");
  curve.AddHorizontal("90%", 0.9, "#000000");
  return common::WriteFileAtomically(s_->out_dir + "/curve.svg",
                                     common::StackCharts({&curve}, "lsnav training on " + summary->map()), error);
}

bool TrainingRun::WriteSummary(const proto::TrainingSummary& summary, std::string* error) const {
  return common::WriteJsonFile(s_->out_dir + "/summary.json", summary, error);
}

bool TrainingRun::stopped() const { return s_->stopped; }
int64_t TrainingRun::updates() const { return s_->updates; }
uint64_t TrainingRun::weights_version() const { return s_->weights_version; }
int64_t TrainingRun::skipped_updates() const { return s_->skipped_updates; }
int64_t TrainingRun::weights_withheld() const { return s_->weights_withheld; }
int64_t TrainingRun::episodes() const {
  std::lock_guard<std::mutex> lock(s_->records_mutex);
  return s_->episodes;
}
double TrainingRun::success_rate() const {
  std::lock_guard<std::mutex> lock(s_->records_mutex);
  return s_->window.Rate(proto::SUCCESS);
}
double TrainingRun::seconds() const { return s_->Seconds(); }
const std::string& TrainingRun::out_dir() const { return s_->out_dir; }

}  // namespace lsnav::learner
