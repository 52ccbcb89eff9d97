#include "common/peers/session_tracker.h"

namespace lsnav::common {

const char* SessionTracker::Check(uint32_t actor_id, uint64_t session, uint64_t writer, uint64_t participant,
                                  uint64_t number) {
  const Key key{actor_id, session};
  auto it = sessions_.find(key);
  if (it == sessions_.end()) {
    if (sessions_.size() >= max_sessions_) {
      sessions_.erase(by_age_.back());
      by_age_.pop_back();
    }
    by_age_.push_front(key);
    sessions_[key] = Entry{writer, participant, number, 1, by_age_.begin()};
    return nullptr;
  }
  Entry& e = it->second;
  if (e.writer != writer) return "session_writer";
  if (number <= e.last) return "duplicate_or_out_of_order";
  if (number - e.last > max_jump_) return "sequence_jump";
  e.last = number;
  ++e.taken;
  by_age_.splice(by_age_.begin(), by_age_, e.age);
  return nullptr;
}

bool SessionTracker::Vouches(uint32_t actor_id, uint64_t session, uint64_t participant) const {
  const auto it = sessions_.find({actor_id, session});
  return it != sessions_.end() && it->second.participant == participant;
}

std::map<SessionTracker::Key, int64_t> SessionTracker::Taken() const {
  std::map<Key, int64_t> taken;
  for (const auto& [key, entry] : sessions_) taken[key] = entry.taken;
  return taken;
}

}  // namespace lsnav::common
