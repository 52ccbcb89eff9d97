#include "common/peers/pending_episodes.h"

namespace lsnav::common {

bool PendingEpisodes::Add(const EpisodeOrigin& origin, const proto::EpisodeRecord& record, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (waiting_.size() >= capacity_) return false;
  waiting_.push_back({origin, record, now});
  return true;
}

int PendingEpisodes::Release(const Vouch& vouch, const Sink& sink, Clock::time_point now) {
  std::deque<Waiting> ready;
  int dropped = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::deque<Waiting> still;
    for (Waiting& w : waiting_) {
      if (vouch(w.origin)) {
        ready.push_back(std::move(w));
      } else if (now - w.since > max_wait_) {
        ++dropped;
      } else {
        still.push_back(std::move(w));
      }
    }
    waiting_.swap(still);
  }
  for (const Waiting& w : ready) sink(w.origin, w.record);  // outside the lock: the sink may be slow
  return dropped;
}

size_t PendingEpisodes::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return waiting_.size();
}

}  // namespace lsnav::common
