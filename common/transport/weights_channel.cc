#include "common/transport/weights_channel.h"

#include <condition_variable>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cmath>
#include <mutex>

#include <spdlog/spdlog.h>

#include <fmt/format.h>

#include "common/math/wall_clock.h"
#include "common/peers/weights_follower.h"
#include "common/transport/dds_entities.h"
#include "common/transport/schema_version.h"
#include "lsnav/dds/weightsPubSubTypes.h"

namespace lsnav::common {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr char kTopic[] = "lsnav_weights";

using WeightsType = lsnav::dds::WeightsPubSubType;

template <typename Qos>
void LatestOnly(Qos* qos) {
  qos->reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos->durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos->history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos->history().depth = 1;
}

}  // namespace

struct WeightsPublisher::Impl {
  dds::DataWriter* writer = nullptr;
  std::string experiment_id;
  uint64_t layout_hash = 0;
  uint64_t session = 0;
};

WeightsPublisher::WeightsPublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WeightsPublisher::~WeightsPublisher() = default;  // the participant deletes its entities

std::unique_ptr<WeightsPublisher> WeightsPublisher::Create(DdsParticipant* participant, uint64_t layout_hash,
                                                           std::string* error) {
  dds::DataWriter* writer = CreateWriter<WeightsType>(participant->entities(), kTopic, LatestOnly<dds::DataWriterQos>);
  if (writer == nullptr) {
    *error = "transport: cannot create the weights writer";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->writer = writer;
  impl->experiment_id = participant->experiment_id();
  impl->layout_hash = layout_hash;
  impl->session = participant->session();
  return std::unique_ptr<WeightsPublisher>(new WeightsPublisher(std::move(impl)));
}

bool WeightsPublisher::Publish(uint64_t version, const std::vector<float>& weights) {
  lsnav::dds::Weights sample;
  sample.experiment_id(impl_->experiment_id);
  sample.schema_version(kSchemaVersion);
  sample.session(impl_->session);
  sample.version(version);
  sample.publish_time_ns(WallClockNanoseconds());
  sample.layout_hash(impl_->layout_hash);
  sample.values(weights);
  return impl_->writer->write(&sample);
}

bool WeightsPublisher::Flush(std::chrono::milliseconds timeout) {
  const double seconds = std::chrono::duration<double>(timeout).count();
  return impl_->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
         ReturnCode_t::RETCODE_OK;
}

int WeightsPublisher::matched() const {
  dds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

struct WeightsSubscriber::Impl : public dds::DataReaderListener {
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& status) override {
    spdlog::debug("weights: {} learner(s) matched", status.current_count);
    if (status.current_count_change < 0) {
      // A learner that shut down (or whose lease DDS saw expire) is gone for good, so the
      // one resumed after it need not wait out the follower's own lease.
      std::lock_guard<std::mutex> lock(mutex);
      follower.Forget(WriterId(status.last_publication_handle));
    }
  }

  void on_data_available(dds::DataReader* reader) override {
    lsnav::dds::Weights sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (sample.experiment_id() != experiment_id) {
        rejections.Reject("experiment_id", "'" + sample.experiment_id() + "'");
      } else if (sample.schema_version() != kSchemaVersion) {
        rejections.Reject("schema_version", std::to_string(sample.schema_version()));
      } else if (sample.layout_hash() != layout_hash) {
        rejections.Reject("layout_hash", std::to_string(sample.layout_hash()));
      } else if (static_cast<int64_t>(sample.values().size()) != num_floats) {
        rejections.Reject("shape", std::to_string(sample.values().size()) + " floats");
      } else {
        Offer(sample, WriterId(info));
      }
    }
  }

  // Keeps the sample as the newest if the follower takes it.
  void Offer(lsnav::dds::Weights& sample, uint64_t writer) {
    std::lock_guard<std::mutex> lock(mutex);
    const uint64_t before = follower.session();
    const WeightsFollower::Verdict verdict =
        follower.Offer(sample.session(), writer, sample.version(), sample.values(), std::chrono::steady_clock::now());
    if (verdict == WeightsFollower::Verdict::kStale) return;  // an older copy, not a fault
    if (verdict != WeightsFollower::Verdict::kApply && verdict != WeightsFollower::Verdict::kSwitch) {
      rejections.Reject(WeightsFollower::Name(verdict),
                        "session " + std::to_string(sample.session()) + " version " + std::to_string(sample.version()));
      return;
    }
    if (verdict == WeightsFollower::Verdict::kSwitch) {
      spdlog::info("weights: following learner session {:016x} from version {}{}", sample.session(), sample.version(),
                   before == 0 ? "" : fmt::format(" (was {:016x}, silent)", before));
    }
    newest.version = sample.version();
    newest.publish_time_ns = sample.publish_time_ns();
    newest.values = std::move(sample.values());
    fresh = true;
    arrived.notify_all();
  }

  dds::DataReader* reader = nullptr;
  std::string experiment_id;
  uint64_t layout_hash = 0;
  int64_t num_floats = 0;
  Rejections rejections{"weights"};
  std::mutex mutex;
  std::condition_variable arrived;  // `fresh` became true
  WeightsFollower follower{WeightsFollower::Options{}};
  bool fresh = false;  // `newest` has not been taken yet
  PolicyWeights newest;
};

WeightsSubscriber::WeightsSubscriber(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

WeightsSubscriber::~WeightsSubscriber() {
  // The listener must not outlive its reader's callbacks.
  if (impl_ && impl_->reader) impl_->reader->set_listener(nullptr);
}

std::unique_ptr<WeightsSubscriber> WeightsSubscriber::Create(DdsParticipant* participant, uint64_t layout_hash,
                                                             int64_t num_floats, std::string* error) {
  auto& e = participant->entities();
  auto impl = std::make_unique<Impl>();
  impl->experiment_id = participant->experiment_id();
  impl->layout_hash = layout_hash;
  impl->num_floats = num_floats;
  impl->reader = CreateReader<WeightsType>(e, kTopic, LatestOnly<dds::DataReaderQos>, impl.get());
  if (impl->reader == nullptr) {
    *error = "transport: cannot create the weights reader";
    return nullptr;
  }
  return std::unique_ptr<WeightsSubscriber>(new WeightsSubscriber(std::move(impl)));
}

bool WeightsSubscriber::TakeNewer(PolicyWeights* weights) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->fresh) return false;
  impl_->fresh = false;
  *weights = std::move(impl_->newest);  // later samples are compared by version alone
  return true;
}

bool WeightsSubscriber::WaitForNewer(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->arrived.wait_for(lock, timeout, [this] { return impl_->fresh; });
}

const Rejections& WeightsSubscriber::rejections() const { return impl_->rejections; }

}  // namespace lsnav::common
