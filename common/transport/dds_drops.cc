#include "common/transport/dds_drops.h"

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

#include <mutex>

namespace lsnav::common {
namespace {

namespace dds = eprosima::fastdds::dds;

std::mutex& Mutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<std::string, int64_t>& Table() {
  static std::map<std::string, int64_t> table;
  return table;
}

class Consumer : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    // Fast DDS 2.9's reader history, refusing a payload over the type's maximum size.
    if (entry.message.find("larger than the history payload size") != std::string::npos) {
      DdsDrops::Count("oversize");
    }
    const std::string key = std::string(entry.context.category ? entry.context.category : "") + ":" +
                            entry.message.substr(0, 40);
    int64_t seen;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seen = ++seen_[key];
      if (seen_.size() > 1000) seen_.clear();  // bounded however varied the messages
    }
    if (seen != 1 && seen % 100 != 0) return;
    const std::string text = fmt::format("fastdds {}: {}{}", entry.context.category ? entry.context.category : "",
                                         entry.message, seen > 1 ? fmt::format(" ({} times)", seen) : "");
    if (entry.kind == dds::Log::Error) {
      spdlog::warn("{}", text);
    } else {
      spdlog::debug("{}", text);
    }
  }

 private:
  std::mutex mutex_;
  std::map<std::string, int64_t> seen_;
};

}  // namespace

void DdsDrops::Install() {
  static std::once_flag once;
  std::call_once(once, [] {
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::make_unique<Consumer>());
  });
}

void DdsDrops::Count(const std::string& reason) {
  std::lock_guard<std::mutex> lock(Mutex());
  ++Table()[reason];
}

std::map<std::string, int64_t> DdsDrops::Counts() {
  std::lock_guard<std::mutex> lock(Mutex());
  return Table();
}

}  // namespace lsnav::common
