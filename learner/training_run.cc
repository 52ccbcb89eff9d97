#include "learner/training_run.h"

#include <google/protobuf/text_format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "common/config/provenance.h"
#include "common/io/output_file.h"
#include "learner/replay/recurrent_replay.h"
#include "learner/run_recorder.h"
#include "learner/trainer.h"

namespace lsnav::learner {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kWait = std::chrono::milliseconds(100);
constexpr double kProgressPeriod = 5.0;  // seconds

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
  std::atomic<int64_t> sequences_inserted{0};
  std::atomic<int64_t> policy_lag_sum{0};  // updates behind, summed over the inserted sequences
  int64_t resumed_from = 0;
  std::atomic<double> first_update_seconds{-1};  // this session's, on Seconds()' clock
  std::atomic<double> training_end_seconds{-1};
  std::atomic<double> budget_spent{0};  // share of RunUntil's budget, for the trainer's schedule
  std::unique_ptr<RunRecorder> recorder;
  Clock::time_point start = Clock::now();

  double Seconds() const {
    return recorder->clock_offset() + std::chrono::duration<double>(Clock::now() - start).count();
  }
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
  if (resume) {
    if (!state->trainer.Load(out_dir + "/checkpoint.pt", error)) return nullptr;
    state->resumed_from = state->trainer.updates();
  }
  std::string config_text;
  google::protobuf::TextFormat::PrintToString(config, &config_text);
  if (!common::WriteFileAtomically(out_dir + "/config.textproto", config_text, error)) return nullptr;
  state->recorder = RunRecorder::Open(out_dir, resume, error);
  if (state->recorder == nullptr) return nullptr;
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
    s_->trainer.SetBudgetSpent(s_->budget_spent);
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
  const int64_t lag = std::max<int64_t>(0, s_->updates - static_cast<int64_t>(sequence.policy_version));
  if (!s_->replay.Insert(sequence, timeout)) return false;
  ++s_->sequences_inserted;
  s_->policy_lag_sum += lag;
  return true;
}

bool TrainingRun::WaitForInsertRoom(std::chrono::milliseconds timeout) {
  return s_->replay.WaitForInsertRoom(timeout);
}

void TrainingRun::AddEpisode(const proto::EpisodeRecord& record) { s_->recorder->AddEpisode(record, s_->Seconds()); }

void TrainingRun::RunUntil(const TrainingBudget& budget, const std::atomic<bool>& stop,
                           const std::function<std::string()>& extra) {
  const double begin = s_->Seconds();
  double next_progress = begin + kProgressPeriod;
  while (!stop) {
    std::this_thread::sleep_for(kWait);
    const double now = s_->Seconds();
    const RunRecorder::Window window = s_->recorder->window();
    if (now >= next_progress) {
      next_progress += kProgressPeriod;
      const double run = now - begin;
      const int64_t new_updates = s_->updates - s_->resumed_from;
      spdlog::info("{:6.0f}s  updates {:6d} ({:4.1f}/s, waiting {:2.0f}%)  episodes {:5d}  success {:5.1f}%  "
                   "lost {:5.1f}%  collision {:5.1f}%  replay {}{}",
                   now, s_->updates.load(), new_updates / run, 100 * s_->starved_ns * 1e-9 / run, window.episodes,
                   100 * window.success, 100 * window.lost, 100 * window.collision, s_->replay.size(),
                   extra ? "  " + extra() : "");
      s_->recorder->AddProgress(now, s_->updates, window);
    }
    s_->budget_spent = budget.Spent(now - begin, s_->updates);
    if (now - begin >= budget.minutes * 60) break;
    if (budget.max_updates > 0 && s_->updates >= budget.max_updates) break;
    if (budget.target_success_rate > 0 && window.full && window.success >= budget.target_success_rate) break;
  }
}

void TrainingRun::Stop() {
  double unset = -1;
  s_->training_end_seconds.compare_exchange_strong(unset, s_->Seconds());
  s_->stopped = true;
  s_->replay.Close();
  if (s_->training.joinable()) s_->training.join();
}

bool TrainingRun::Finish(proto::TrainingSummary* summary, std::string* error) {
  Stop();
  if (!s_->trainer.Save(s_->out_dir + "/checkpoint.pt", error) ||
      !s_->trainer.SaveModel(s_->out_dir + "/model.pt", error)) {
    return false;
  }
  RunFacts facts;
  facts.configured_map = s_->config.simulator().map();
  facts.clock_offset = s_->recorder->clock_offset();
  facts.first_update_seconds = s_->first_update_seconds;
  facts.training_end_seconds = s_->training_end_seconds;
  proto::TrainingSummary& c = facts.counts;
  c.set_experiment_id(s_->config.experiment_id());
  c.set_commit(common::BuildCommit());
  c.set_config_hash(common::ConfigHash(s_->config));
  c.set_updates(s_->trainer.updates());
  c.set_resumed_from_update(s_->resumed_from);
  c.set_sequences_inserted(s_->sequences_inserted);
  if (s_->sequences_inserted > 0) {
    c.set_mean_policy_lag_updates(static_cast<double>(s_->policy_lag_sum) / s_->sequences_inserted);
  }
  c.set_weights_version_final(s_->weights_version);
  c.set_skipped_updates(s_->skipped_updates);
  c.set_weights_withheld(s_->weights_withheld);
  c.set_final_learning_rate(s_->trainer.learning_rate());
  return s_->recorder->Finish(facts, summary, error);
}

bool TrainingRun::WriteSummary(const proto::TrainingSummary& summary, std::string* error) const {
  return s_->recorder->WriteSummary(summary, error);
}

bool TrainingRun::stopped() const { return s_->stopped; }
int64_t TrainingRun::updates() const { return s_->updates; }
uint64_t TrainingRun::weights_version() const { return s_->weights_version; }
int64_t TrainingRun::skipped_updates() const { return s_->skipped_updates; }
int64_t TrainingRun::weights_withheld() const { return s_->weights_withheld; }
int64_t TrainingRun::episodes() const { return s_->recorder->window().episodes; }
double TrainingRun::success_rate() const { return s_->recorder->window().success; }
double TrainingRun::seconds() const { return s_->Seconds(); }
const std::string& TrainingRun::out_dir() const { return s_->out_dir; }

}  // namespace lsnav::learner
