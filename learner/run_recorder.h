#pragma once

#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <mutex>
#include <string>

#include "learner/outcome_window.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::learner {

// What the learner knows at the end of a session, besides the episode records.
// Times are on the run's clock, which a resumed run continues (clock_offset).
struct RunFacts {
  // The learner's own counts, which the summary carries as they are: experiment_id,
  // updates, resumed_from_update, sequences_inserted (this session),
  // mean_policy_lag_updates, weights_version_final, skipped_updates, weights_withheld,
  // final_learning_rate.
  proto::TrainingSummary counts;
  std::string configured_map;       // the map if no record names one
  double clock_offset = 0;          // where this session's clock started
  double first_update_seconds = -1;
  double training_end_seconds = 0;  // when training stopped (a drain after it is not counted)
};

// The one formula for summary.json's figures, from the facts and the episodes.jsonl
// records (the whole run's, one JSON record per line; a line cut by a kill is skipped).
// Totals are the whole run's; rates are this session's, over its training time.
proto::TrainingSummary SummariseRun(const RunFacts& facts, std::istream& episodes);

// A run directory's records: episodes.jsonl (each record stamped with the run clock),
// progress.csv, curve.svg and summary.json. On resume it reads the records already there
// and carries on their window and clock. The episode methods are thread-safe.
class RunRecorder {
 public:
  struct Window {
    int64_t episodes = 0;
    double success = 0, lost = 0, collision = 0;
    bool full = false;
  };

  static std::unique_ptr<RunRecorder> Open(const std::string& out_dir, bool resume, std::string* error);

  // The latest record's time on a resumed run, 0 on a fresh one.
  double clock_offset() const { return clock_offset_; }
  void AddEpisode(const proto::EpisodeRecord& record, double seconds);
  Window window() const;
  // A progress.csv row; flushes the episode log (a killed learner keeps it).
  void AddProgress(double seconds, int64_t updates, const Window& window);
  // curve.svg (training_curve.h) and summary.json (SummariseRun), from the episode log.
  bool Finish(const RunFacts& facts, proto::TrainingSummary* summary, std::string* error);
  // Rewrites summary.json with what the caller added (counts it alone knows); the figures
  // SummariseRun made are not to be changed.
  bool WriteSummary(const proto::TrainingSummary& summary, std::string* error) const;
  const std::string& out_dir() const { return out_dir_; }

 private:
  RunRecorder() = default;

  std::string out_dir_;
  double clock_offset_ = 0;
  mutable std::mutex mutex_;  // guards the episode log and window
  std::ofstream episodes_file_;
  OutcomeWindow window_;
  int64_t episodes_ = 0;
  std::ofstream progress_;  // the progress thread's
};

}  // namespace lsnav::learner
