#include "learner/run_recorder.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "common/cli/json_output.h"
#include "common/io/output_file.h"
#include "learner/episode_log.h"
#include "learner/training_curve.h"

namespace lsnav::learner {
proto::TrainingSummary SummariseRun(const RunFacts& facts, std::istream& episodes) {
  OutcomeWindow last;
  int64_t count = 0, steps = 0, session_steps = 0, steady_steps = 0;
  double best = 0, seconds_to_90 = -1;
  std::set<std::string> maps;
  const double end = facts.training_end_seconds;
  ForEachEpisodeRecord(episodes, [&](const proto::EpisodeRecord& record) {
    last.Add(record.outcome());
    ++count;
    steps += record.steps();
    const double t = record.wall_seconds();
    if (t >= facts.clock_offset && t <= end) session_steps += record.steps();
    if (facts.first_update_seconds >= 0 && t >= facts.first_update_seconds && t <= end) steady_steps += record.steps();
    maps.insert(record.map());
    if (!last.Full()) return;
    best = std::max(best, last.Rate(proto::SUCCESS));
    if (seconds_to_90 < 0 && last.Rate(proto::SUCCESS) >= 0.9) seconds_to_90 = t;
  });
  proto::TrainingSummary s = facts.counts;
  // Trained on simulator.training_maps, the run has no one map to name.
  s.set_map(maps.empty() ? facts.configured_map : maps.size() == 1 ? *maps.begin() : std::to_string(maps.size()) + " maps");
  s.set_episodes(count);
  s.set_success_rate_last_100(last.Rate(proto::SUCCESS));
  s.set_lost_rate_last_100(last.Rate(proto::LOST));
  s.set_collision_rate_last_100(last.Rate(proto::COLLISION));
  s.set_false_arrival_rate_last_100(last.Rate(proto::FALSE_ARRIVAL));
  s.set_timeout_rate_last_100(last.Rate(proto::TIMEOUT));
  s.set_best_success_rate_last_100(best);
  s.set_seconds_to_90_percent(seconds_to_90);
  s.set_env_steps(steps);
  s.set_wall_seconds(end);
  const double session = end - facts.clock_offset;
  const int64_t session_updates = s.updates() - s.resumed_from_update();
  if (session > 0) {
    s.set_env_steps_per_s(session_steps / session);
    s.set_updates_per_s(session_updates / session);
    s.set_sequences_per_s(s.sequences_inserted() / session);
  }
  if (facts.first_update_seconds >= 0 && end > facts.first_update_seconds) {
    const double training = end - facts.first_update_seconds;
    s.set_training_seconds(training);
    s.set_steady_env_steps_per_s(steady_steps / training);
    s.set_steady_updates_per_s((session_updates - 1) / training);  // the first update starts the span
  }
  return s;
}

std::unique_ptr<RunRecorder> RunRecorder::Open(const std::string& out_dir, bool resume, std::string* error) {
  std::unique_ptr<RunRecorder> r(new RunRecorder());
  r->out_dir_ = out_dir;
  const std::string episodes_path = out_dir + "/episodes.jsonl";
  if (resume) {
    std::ifstream records(episodes_path);
    ForEachEpisodeRecord(records, [&](const proto::EpisodeRecord& record) {
      r->window_.Add(record.outcome());
      r->clock_offset_ = std::max(r->clock_offset_, record.wall_seconds());
      ++r->episodes_;
    });
  }
  const auto mode = resume ? std::ios::app : std::ios::trunc;
  const bool new_progress = !resume || !std::filesystem::exists(out_dir + "/progress.csv");
  r->episodes_file_.open(episodes_path, mode);
  r->progress_.open(out_dir + "/progress.csv", mode);
  if (!r->episodes_file_ || !r->progress_) {
    *error = out_dir + ": cannot write the run's records";
    return nullptr;
  }
  if (new_progress) r->progress_ << "seconds,episodes,updates,success_rate_last_100,lost_rate_last_100\n";
  return r;
}

void RunRecorder::AddEpisode(const proto::EpisodeRecord& record, double seconds) {
  proto::EpisodeRecord stamped = record;
  stamped.set_wall_seconds(seconds);
  std::lock_guard<std::mutex> lock(mutex_);
  episodes_file_ << common::ToJson(stamped) << '\n';
  window_.Add(record.outcome());
  ++episodes_;
}

RunRecorder::Window RunRecorder::window() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {episodes_, window_.Rate(proto::SUCCESS), window_.Rate(proto::LOST), window_.Rate(proto::COLLISION),
          window_.Full()};
}

void RunRecorder::AddProgress(double seconds, int64_t updates, const Window& w) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    episodes_file_.flush();
  }
  progress_ << seconds << ',' << w.episodes << ',' << updates << ',' << w.success << ',' << w.lost << std::endl;
}

bool RunRecorder::Finish(const RunFacts& facts, proto::TrainingSummary* summary, std::string* error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    episodes_file_.flush();
  }
  std::ifstream records(out_dir_ + "/episodes.jsonl");  // the rates come from what was written
  *summary = SummariseRun(facts, records);
  std::ifstream again(out_dir_ + "/episodes.jsonl");
  const std::string svg = RenderTrainingCurves({ReadTrainingCurve(again, summary->experiment_id())},
                                               "lsnav training on " + summary->map());
  return common::WriteFileAtomically(out_dir_ + "/curve.svg", svg, error) && WriteSummary(*summary, error);
}

bool RunRecorder::WriteSummary(const proto::TrainingSummary& summary, std::string* error) const {
  return common::WriteJsonFile(out_dir_ + "/summary.json", summary, error);
}

}  // namespace lsnav::learner
