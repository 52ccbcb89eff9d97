#include "common/transport/episode_stats_channel.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <climits>
#include <cmath>

#include "common/transport/dds_entities.h"
#include "common/transport/sample_fields.h"
#include "common/transport/schema_version.h"
#include "lsnav/dds/episode_statsPubSubTypes.h"

namespace lsnav::common {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr char kTopic[] = "lsnav_episode_stats";
constexpr int kMaxQueued = 256;
using StatsType = lsnav::dds::EpisodeStatsPubSubType;

template <typename Qos>
void NothingLost(Qos* qos) {
  ReliableKeepAll(qos, kMaxQueued);
}

}  // namespace

struct EpisodeStatsPublisher::Impl {
  dds::DataWriter* writer = nullptr;
  std::string experiment_id;
  uint32_t actor_id = 0;
  uint64_t session = 0;
};

EpisodeStatsPublisher::EpisodeStatsPublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EpisodeStatsPublisher::~EpisodeStatsPublisher() = default;  // the participant deletes its entities

std::unique_ptr<EpisodeStatsPublisher> EpisodeStatsPublisher::Create(DdsParticipant* participant, uint32_t actor_id,
                                                                     std::string* error) {
  dds::DataWriter* writer =
      CreateWriter<StatsType>(participant->entities(), kTopic, NothingLost<dds::DataWriterQos>);
  if (writer == nullptr) {
    *error = "transport: cannot create the episode-stats writer";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->writer = writer;
  impl->experiment_id = participant->experiment_id();
  impl->actor_id = actor_id;
  impl->session = participant->session();
  return std::unique_ptr<EpisodeStatsPublisher>(new EpisodeStatsPublisher(std::move(impl)));
}

bool EpisodeStatsPublisher::Publish(const proto::EpisodeRecord& r) {
  lsnav::dds::EpisodeStats s;
  s.experiment_id(impl_->experiment_id);
  s.schema_version(kSchemaVersion);
  s.actor_id(impl_->actor_id);
  s.session(impl_->session);
  return FillEpisodeRecord(r, &s) && impl_->writer->write(&s);
}

int EpisodeStatsPublisher::matched() const {
  dds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

struct EpisodeStatsSubscriber::Impl : public dds::DataReaderListener {
  void on_data_available(dds::DataReader* reader) override {
    lsnav::dds::EpisodeStats s;
    dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) Accept(s, ParticipantId(info));
    }
  }

  void Accept(const lsnav::dds::EpisodeStats& s, uint64_t participant) {
    const std::string who = "actor " + std::to_string(s.actor_id());
    if (s.experiment_id() != experiment_id) return rejections.Reject("experiment_id", who);
    if (s.schema_version() != kSchemaVersion) return rejections.Reject("schema_version", who);
    // Bounded by the type (MAX_EPISODE_RECORD_BYTES), then checked field by field.
    proto::EpisodeRecord r;
    if (!r.ParseFromArray(s.record().data(), static_cast<int>(s.record().size()))) {
      return rejections.Reject("record", who);
    }
    if (const char* field = EpisodeRejection(r, limits)) return rejections.Reject(field, who);
    sink(EpisodeOrigin{s.actor_id(), s.session(), participant}, r);
  }

  dds::DataReader* reader = nullptr;
  std::string experiment_id;
  EpisodeLimits limits;
  Sink sink;
  Rejections rejections{"episode_stats"};
};

EpisodeStatsSubscriber::EpisodeStatsSubscriber(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

EpisodeStatsSubscriber::~EpisodeStatsSubscriber() {
  // The listener must not outlive its reader's callbacks.
  if (impl_ && impl_->reader) impl_->reader->set_listener(nullptr);
}

std::unique_ptr<EpisodeStatsSubscriber> EpisodeStatsSubscriber::Create(DdsParticipant* participant,
                                                                       const EpisodeLimits& limits, Sink sink,
                                                                       std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->experiment_id = participant->experiment_id();
  impl->limits = limits;
  impl->sink = std::move(sink);
  impl->reader = CreateReader<StatsType>(participant->entities(), kTopic, NothingLost<dds::DataReaderQos>, impl.get());
  if (impl->reader == nullptr) {
    *error = "transport: cannot create the episode-stats reader";
    return nullptr;
  }
  return std::unique_ptr<EpisodeStatsSubscriber>(new EpisodeStatsSubscriber(std::move(impl)));
}

const Rejections& EpisodeStatsSubscriber::rejections() const { return impl_->rejections; }

}  // namespace lsnav::common
