#include "learner/replay/recurrent_replay.h"

#include <algorithm>
#include <cmath>

namespace lsnav::learner {

RecurrentReplay::RecurrentReplay(const proto::ReplayOptions& options, uint64_t seed)
    : options_(options),
      slots_(options.capacity_sequences()),
      tree_(options.capacity_sequences()),
      limiter_(options.samples_per_insert(), options.min_size_to_sample(),
               options.samples_per_insert_tolerance() * options.samples_per_insert()),
      rng_(seed) {}

bool RecurrentReplay::Insert(common::Sequence sequence, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!can_insert_.wait_for(lock, timeout, [&] { return closed_ || limiter_.CanInsert(); }) || closed_) {
    return false;
  }
  const int64_t key = next_key_++;
  Slot& slot = slots_[key % slots_.size()];  // FIFO: the oldest slot is reused
  const double priority = sequence.priority >= 0 ? sequence.priority : max_priority_;
  slot.key = key;
  slot.sequence = std::move(sequence);
  tree_.Set(static_cast<int>(key % slots_.size()), std::pow(priority, options_.priority_exponent()));
  size_ = std::min<int64_t>(size_ + 1, static_cast<int64_t>(slots_.size()));
  limiter_.Inserted();
  can_sample_.notify_all();
  return true;
}

bool RecurrentReplay::WaitForInsertRoom(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return can_insert_.wait_for(lock, timeout, [&] { return closed_ || limiter_.CanInsert(); }) && !closed_;
}

bool RecurrentReplay::Sample(int count, std::chrono::milliseconds timeout, std::vector<SampledSequence>* batch) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!can_sample_.wait_for(lock, timeout, [&] { return closed_ || limiter_.CanSample(count); }) || closed_) {
    return false;
  }
  batch->clear();
  const double total = tree_.Total();
  std::uniform_real_distribution<double> mass(0.0, total);
  double max_weight = 0;
  for (int i = 0; i < count; ++i) {
    const int index = tree_.Find(mass(rng_));
    const double probability = tree_.Get(index) / total;
    const double weight = std::pow(static_cast<double>(size_) * probability, -options_.importance_exponent());
    max_weight = std::max(max_weight, weight);
    batch->push_back({slots_[index].key, weight, slots_[index].sequence});
  }
  for (SampledSequence& s : *batch) s.weight /= max_weight;
  limiter_.Sampled(count);
  can_insert_.notify_all();
  return true;
}

void RecurrentReplay::UpdatePriorities(const std::vector<int64_t>& keys, const std::vector<double>& priorities) {
  std::lock_guard<std::mutex> lock(mutex_);
  double largest = 0;
  for (size_t i = 0; i < keys.size(); ++i) {
    const size_t index = keys[i] % slots_.size();
    if (slots_[index].key != keys[i]) continue;  // evicted since it was sampled
    const double p = std::max(priorities[i], 1e-6);
    largest = std::max(largest, p);
    tree_.Set(static_cast<int>(index), std::pow(p, options_.priority_exponent()));
  }
  if (largest > 0) max_priority_ = std::max(options_.new_priority_decay() * max_priority_, largest);
}

void RecurrentReplay::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  can_insert_.notify_all();
  can_sample_.notify_all();
}

int64_t RecurrentReplay::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return size_;
}

int64_t RecurrentReplay::inserts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return limiter_.inserts();
}

double RecurrentReplay::new_sequence_priority() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return max_priority_;
}

int64_t RecurrentReplay::samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return limiter_.samples();
}

int64_t RecurrentReplay::payload_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int64_t bytes = 0;
  for (const Slot& slot : slots_) {
    const auto& s = slot.sequence;
    bytes += (s.observations.size() + s.rewards.size() + s.discounts.size() + s.initial_h.size() +
              s.initial_c.size()) * sizeof(float) + s.actions.size() * sizeof(int32_t) + s.valid.size();
  }
  return bytes;
}

}  // namespace lsnav::learner
