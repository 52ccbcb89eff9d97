#include "learner/replay/rate_limiter.h"

namespace lsnav::learner {

RateLimiter::RateLimiter(double samples_per_insert, int64_t min_size, double error_buffer)
    : samples_per_insert_(samples_per_insert), min_size_(min_size), error_buffer_(error_buffer) {}

double RateLimiter::Lead() const {
  return samples_ - samples_per_insert_ * static_cast<double>(inserts_ - min_size_);
}

bool RateLimiter::CanInsert() const {
  if (inserts_ < min_size_) return true;
  // After this insert the learner would lag by Lead() - samples_per_insert.
  return Lead() - samples_per_insert_ >= -error_buffer_;
}

bool RateLimiter::CanSample(int64_t count) const {
  if (inserts_ < min_size_) return false;
  return Lead() + count <= error_buffer_;
}

}  // namespace lsnav::learner
