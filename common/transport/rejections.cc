#include "common/transport/rejections.h"

#include <spdlog/spdlog.h>

namespace lsnav::common {

void Rejections::Reject(const std::string& reason, const std::string& detail) {
  int64_t count;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    count = ++counts_[reason];
  }
  if (count == 1 || count % 100 == 0) {
    spdlog::warn("{}: rejected sample #{} for {}: {}", topic_, count, reason, detail);
  }
}

std::map<std::string, int64_t> Rejections::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

int64_t Rejections::total() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int64_t total = 0;
  for (const auto& [reason, count] : counts_) total += count;
  return total;
}

}  // namespace lsnav::common
