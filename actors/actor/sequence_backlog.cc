#include "actors/actor/sequence_backlog.h"

namespace lsnav::actors {

void SequenceBacklog::Push(common::Sequence&& sequence) {
  queue_.push_back(std::move(sequence));
  while (static_cast<int>(queue_.size()) > capacity_) {
    queue_.pop_front();
    ++dropped_;
  }
}

}  // namespace lsnav::actors
