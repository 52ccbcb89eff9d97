#include "common/transport/actor_report_channel.h"

#include <mutex>

#include "common/transport/dds_entities.h"
#include "common/transport/sample_limits.h"
#include "common/transport/schema_version.h"
#include "lsnav/dds/actor_reportPubSubTypes.h"

namespace lsnav::common {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr char kTopic[] = "lsnav_actor_reports";
// Deep enough that reports from many actors, which share the reader's one instance,
// are all taken before any is replaced.
constexpr int kDepth = 64;
// More than any actor sends in a run (~1,000 sequences/s for a year is 3e10).
constexpr int64_t kMaxSequencesSent = int64_t{1} << 50;
using ReportType = lsnav::dds::ActorReportPubSubType;

template <typename Qos>
void Newest(Qos* qos) {
  ReliableKeepLast(qos, kDepth);
}

}  // namespace

struct ActorReportPublisher::Impl {
  dds::DataWriter* writer = nullptr;
  std::string experiment_id;
  uint32_t actor_id = 0;
  uint64_t session = 0;
};

ActorReportPublisher::ActorReportPublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ActorReportPublisher::~ActorReportPublisher() = default;  // the participant deletes its entities

std::unique_ptr<ActorReportPublisher> ActorReportPublisher::Create(DdsParticipant* participant, uint32_t actor_id,
                                                                   std::string* error) {
  dds::DataWriter* writer = CreateWriter<ReportType>(participant->entities(), kTopic, [](dds::DataWriterQos* q) {
    Newest(q);
    // The last report is waited for: heartbeats every 100 ms (Fast DDS's default is 3 s)
    // make the learner acknowledge it promptly even when a piggybacked one is missed. A
    // CI run under load once waited over 1 s with the default.
    q->reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100 * 1000 * 1000);
  });
  if (writer == nullptr) {
    *error = "transport: cannot create the actor-report writer";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->writer = writer;
  impl->experiment_id = participant->experiment_id();
  impl->actor_id = actor_id;
  impl->session = participant->session();
  return std::unique_ptr<ActorReportPublisher>(new ActorReportPublisher(std::move(impl)));
}

bool ActorReportPublisher::Publish(int64_t sequences_sent, uint64_t weights_version, bool stopped, int timeout_ms) {
  lsnav::dds::ActorReport r;
  r.experiment_id(impl_->experiment_id);
  r.schema_version(kSchemaVersion);
  r.actor_id(impl_->actor_id);
  r.session(impl_->session);
  r.sequences_sent(sequences_sent);
  r.weights_version(weights_version);
  r.stopped(stopped);
  if (!impl_->writer->write(&r)) return false;
  if (!stopped) return true;
  const eprosima::fastrtps::Duration_t timeout(timeout_ms / 1000, (timeout_ms % 1000) * 1000000u);
  return impl_->writer->wait_for_acknowledgments(timeout) == ReturnCode_t::RETCODE_OK;
}

struct ActorReportSubscriber::Impl : public dds::DataReaderListener {
  void on_data_available(dds::DataReader* reader) override {
    lsnav::dds::ActorReport r;
    dds::SampleInfo info;
    while (reader->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) Accept(r, ParticipantId(info));
    }
  }

  void Accept(const lsnav::dds::ActorReport& r, uint64_t participant) {
    const std::string who = "actor " + std::to_string(r.actor_id());
    if (r.experiment_id() != experiment_id) return rejections.Reject("experiment_id", who);
    if (r.schema_version() != kSchemaVersion) return rejections.Reject("schema_version", who);
    if (r.session() == 0) return rejections.Reject("session", who);
    if (r.sequences_sent() < 0 || r.sequences_sent() > kMaxSequencesSent) {
      return rejections.Reject("sequences_sent", who);
    }
    std::lock_guard<std::mutex> lock(mutex);
    const std::pair<uint32_t, uint64_t> key{r.actor_id(), r.session()};
    auto it = latest.find(key);
    if (it == latest.end()) {
      if (latest.size() >= kMaxActorSessions) return rejections.Reject("too_many_sessions", who);
      it = latest.emplace(key, ActorReport{r.actor_id(), r.session(), participant, 0, 0, false}).first;
    }
    ActorReport& kept = it->second;
    // Another participant copying a session id it overheard cannot change its counts.
    if (kept.participant != participant) return rejections.Reject("participant", who);
    if (r.sequences_sent() < kept.sequences_sent) return rejections.Reject("sequences_sent", who);
    kept.sequences_sent = r.sequences_sent();
    kept.weights_version = r.weights_version();
    kept.stopped = kept.stopped || r.stopped();
  }

  dds::DataReader* reader = nullptr;
  std::string experiment_id;
  mutable std::mutex mutex;
  std::map<std::pair<uint32_t, uint64_t>, ActorReport> latest;
  Rejections rejections{"actor_reports"};
};

ActorReportSubscriber::ActorReportSubscriber(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ActorReportSubscriber::~ActorReportSubscriber() {
  // The listener must not outlive its reader's callbacks.
  if (impl_ && impl_->reader) impl_->reader->set_listener(nullptr);
}

std::unique_ptr<ActorReportSubscriber> ActorReportSubscriber::Create(DdsParticipant* participant, std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->experiment_id = participant->experiment_id();
  impl->reader = CreateReader<ReportType>(participant->entities(), kTopic, Newest<dds::DataReaderQos>, impl.get());
  if (impl->reader == nullptr) {
    *error = "transport: cannot create the actor-report reader";
    return nullptr;
  }
  return std::unique_ptr<ActorReportSubscriber>(new ActorReportSubscriber(std::move(impl)));
}

std::map<std::pair<uint32_t, uint64_t>, ActorReport> ActorReportSubscriber::Latest() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->latest;
}

const Rejections& ActorReportSubscriber::rejections() const { return impl_->rejections; }

}  // namespace lsnav::common
