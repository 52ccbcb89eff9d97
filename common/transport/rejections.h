#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace lsnav::common {

// Samples that did not fit, counted by reason ("experiment_id", "layout_hash", ...).
// A rejected sample is dropped, never trusted; the first of each reason, and then every
// 100th, is logged, so a flood cannot drown the log. Thread-safe.
class Rejections {
 public:
  explicit Rejections(std::string topic) : topic_(std::move(topic)) {}
  void Reject(const std::string& reason, const std::string& detail);
  std::map<std::string, int64_t> counts() const;
  int64_t total() const;

 private:
  const std::string topic_;
  mutable std::mutex mutex_;
  std::map<std::string, int64_t> counts_;
};

}  // namespace lsnav::common
