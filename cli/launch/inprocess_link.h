#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "actors/actor/experience_sink.h"
#include "actors/actor/weights_source.h"
#include "actors/sim/trajectory_file.h"
#include "learner/training_run.h"

namespace lsnav::cli::launch {

// What DDS is between an lsnav-actor and lsnav-learner, inside one process: the newest
// weights handed from the training thread to the actor's (a mailbox), and the actor's
// sequences and episodes handed straight to the TrainingRun. Room is the replay's rate
// limiter; the learner is there until the run stops. Every `trajectory_every`-th episode's
// trajectory goes to `trajectories`.
class InProcessLink : public actors::WeightsSource, public actors::ExperienceSink {
 public:
  InProcessLink(const std::string& trajectories_path, int trajectory_every);
  // The run is made after the link, which it broadcasts to; set it before the actor runs.
  void set_run(learner::TrainingRun* run) { run_ = run; }

  // The training thread's end (TrainingRun::WeightsSink).
  void Publish(uint64_t version, const std::vector<float>& weights);

  bool TakeNewer(common::PolicyWeights* weights) override;
  bool WaitForNewer(std::chrono::milliseconds timeout) override;

  bool LearnerPresent() const override;
  bool HasRoom() override;
  bool WaitForRoom(std::chrono::milliseconds timeout) override;
  bool Send(const common::Sequence& sequence) override;
  bool SendEpisode(const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) override;
  bool Flush(std::chrono::milliseconds) override { return true; }  // handed over synchronously

 private:
  learner::TrainingRun* run_ = nullptr;  // set once the run exists
  actors::sim::TrajectoryWriter trajectories_;
  const int trajectory_every_;
  int64_t episodes_ = 0;

  std::mutex mutex_;
  std::condition_variable arrived_;
  bool fresh_ = false;
  common::PolicyWeights newest_;
};

}  // namespace lsnav::cli::launch
