#pragma once

#include <cstdint>

namespace lsnav::learner {

// Keeps the replay ratio near samples_per_insert, as Reverb's SampleToInsertRatio does:
// once min_size sequences are in, samples - samples_per_insert * (inserts - min_size)
// must stay within +-error_buffer. Inserting too far ahead of sampling (or sampling
// ahead of inserting) is refused until the other side catches up. Not thread-safe;
// RecurrentReplay calls it under its lock.
class RateLimiter {
 public:
  /// error_buffer in samples
  RateLimiter(double samples_per_insert, int64_t min_size, double error_buffer);

  bool CanInsert() const;
  bool CanSample(int64_t count) const;
  void Inserted() { ++inserts_; }
  void Sampled(int64_t count) { samples_ += count; }

  int64_t inserts() const { return inserts_; }
  int64_t samples() const { return samples_; }

 private:
  double Lead() const;  // samples - expected samples

  const double samples_per_insert_;
  const int64_t min_size_;
  const double error_buffer_;
  int64_t inserts_ = 0;
  int64_t samples_ = 0;
};

}  // namespace lsnav::learner
