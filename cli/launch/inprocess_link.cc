#include "cli/launch/inprocess_link.h"

#include "common/math/wall_clock.h"

namespace lsnav::cli::launch {

InProcessLink::InProcessLink(const std::string& trajectories_path, int trajectory_every)
    : trajectories_(trajectories_path), trajectory_every_(trajectory_every) {}

void InProcessLink::Publish(uint64_t version, const std::vector<float>& weights) {
  std::lock_guard<std::mutex> lock(mutex_);
  newest_.version = version;
  newest_.publish_time_ns = common::WallClockNanoseconds();
  newest_.values = weights;
  fresh_ = true;
  arrived_.notify_all();
}

bool InProcessLink::TakeNewer(common::PolicyWeights* weights) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fresh_) return false;
  fresh_ = false;
  *weights = newest_;
  return true;
}

bool InProcessLink::WaitForNewer(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return arrived_.wait_for(lock, timeout, [this] { return fresh_; });
}

bool InProcessLink::LearnerPresent() const { return !run_->stopped(); }

bool InProcessLink::HasRoom() { return run_->WaitForInsertRoom(std::chrono::milliseconds(0)); }

bool InProcessLink::WaitForRoom(std::chrono::milliseconds timeout) { return run_->WaitForInsertRoom(timeout); }

bool InProcessLink::Send(const common::Sequence& sequence) { return run_->Insert(sequence, std::chrono::milliseconds(0)); }

bool InProcessLink::SendEpisode(const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) {
  run_->AddEpisode(record);
  if (++episodes_ % trajectory_every_ == 0) trajectories_.Append(trajectory);
  return true;
}

}  // namespace lsnav::cli::launch
