#include "common/transport/sequence_channel.h"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <cmath>

#include "common/transport/dds_entities.h"
#include "common/transport/weights_channel.h"
#include "lsnav/dds/sequencePubSubTypes.h"

namespace lsnav::common {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr char kTopic[] = "lsnav_sequences";
constexpr int kMaxQueued = 256;  // samples a writer or reader holds before backpressure

dds::Topic* SequenceTopic(dds::DomainParticipant* participant) {
  return FindOrCreateTopic<lsnav::dds::SequenceSamplePubSubType>(participant, kTopic);
}

template <typename Qos>
void NothingLost(Qos* qos) {
  qos->reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos->history().kind = dds::KEEP_ALL_HISTORY_QOS;
  qos->resource_limits().max_samples = kMaxQueued;
  qos->resource_limits().max_instances = 1;
  qos->resource_limits().max_samples_per_instance = kMaxQueued;
}

bool AllFinite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

}  // namespace

struct SequencePublisher::Impl {
  dds::DataWriter* writer = nullptr;
  std::string experiment_id;
  SequenceShape shape;
  uint32_t actor_id = 0;
};

SequencePublisher::SequencePublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SequencePublisher::~SequencePublisher() = default;

std::unique_ptr<SequencePublisher> SequencePublisher::Create(DdsParticipant* participant, const SequenceShape& shape,
                                                             uint32_t actor_id, std::string* error) {
  auto& e = participant->entities();
  dds::Topic* topic = SequenceTopic(e.participant);
  dds::DataWriterQos qos = e.publisher->get_default_datawriter_qos();
  NothingLost(&qos);
  dds::DataWriter* writer = topic ? e.publisher->create_datawriter(topic, qos) : nullptr;
  if (writer == nullptr) {
    *error = "transport: cannot create the sequence writer";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->writer = writer;
  impl->experiment_id = participant->experiment_id();
  impl->shape = shape;
  impl->actor_id = actor_id;
  return std::unique_ptr<SequencePublisher>(new SequencePublisher(std::move(impl)));
}

bool SequencePublisher::Publish(const Sequence& s) {
  lsnav::dds::SequenceSample sample;
  sample.experiment_id(impl_->experiment_id);
  sample.schema_version(kSchemaVersion);
  sample.layout_hash(impl_->shape.layout_hash);
  sample.actor_id(impl_->actor_id);
  sample.sequence_number(next_number_);
  sample.policy_version(s.policy_version);
  sample.length(s.length);
  sample.observation_size(s.observation_size);
  sample.observations(s.observations);
  sample.actions(std::vector<int32_t>(s.actions.begin(), s.actions.end()));
  sample.rewards(s.rewards);
  sample.discounts(s.discounts);
  sample.valid(s.valid);
  sample.initial_h(s.initial_h);
  sample.initial_c(s.initial_c);
  sample.priority(s.priority);
  if (!impl_->writer->write(&sample)) return false;
  ++next_number_;
  return true;
}

int SequencePublisher::matched() const {
  dds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

struct SequenceSubscriber::Impl : public dds::DataReaderListener {
  void on_data_available(dds::DataReader* reader) override {
    lsnav::dds::SequenceSample s;
    dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) Accept(s);
    }
  }

  void Accept(const lsnav::dds::SequenceSample& s) {
    const std::string who = "actor " + std::to_string(s.actor_id()) + " #" + std::to_string(s.sequence_number());
    const size_t length = shape.length, obs = shape.observation_size, hidden = shape.hidden_size;
    if (s.experiment_id() != experiment_id) return rejections.Reject("experiment_id", who);
    if (s.schema_version() != kSchemaVersion) return rejections.Reject("schema_version", who);
    if (s.layout_hash() != shape.layout_hash) return rejections.Reject("layout_hash", who);
    if (s.length() != length || s.observation_size() != obs || s.observations().size() != (length + 1) * obs ||
        s.actions().size() != length || s.rewards().size() != length || s.discounts().size() != length ||
        s.valid().size() != length || s.initial_h().size() != hidden || s.initial_c().size() != hidden) {
      return rejections.Reject("shape", who);
    }
    if (!AllFinite(s.observations()) || !AllFinite(s.rewards()) || !AllFinite(s.discounts()) ||
        !AllFinite(s.initial_h()) || !AllFinite(s.initial_c()) || !std::isfinite(s.priority())) {
      return rejections.Reject("non_finite", who);
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      uint64_t& last = last_number[s.actor_id()];
      if (s.sequence_number() <= last) return rejections.Reject("duplicate_or_out_of_order", who);
      last = s.sequence_number();
      ++received[s.actor_id()];
    }
    Sequence out;
    out.length = s.length();
    out.observation_size = s.observation_size();
    out.observations = s.observations();
    out.actions.assign(s.actions().begin(), s.actions().end());
    out.rewards = s.rewards();
    out.discounts = s.discounts();
    out.valid = s.valid();
    out.initial_h = s.initial_h();
    out.initial_c = s.initial_c();
    out.actor_id = s.actor_id();
    out.policy_version = s.policy_version();
    out.priority = s.priority();
    sink(std::move(out));
  }

  dds::DataReader* reader = nullptr;
  std::string experiment_id;
  SequenceShape shape;
  Sink sink;
  Rejections rejections{"sequences"};
  mutable std::mutex mutex;
  std::map<uint32_t, uint64_t> last_number;
  std::map<uint32_t, int64_t> received;
};

SequenceSubscriber::SequenceSubscriber(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SequenceSubscriber::~SequenceSubscriber() {
  if (impl_ && impl_->reader) impl_->reader->set_listener(nullptr);
}

std::unique_ptr<SequenceSubscriber> SequenceSubscriber::Create(DdsParticipant* participant,
                                                               const SequenceShape& shape, Sink sink,
                                                               std::string* error) {
  auto& e = participant->entities();
  auto impl = std::make_unique<Impl>();
  impl->experiment_id = participant->experiment_id();
  impl->shape = shape;
  impl->sink = std::move(sink);
  dds::Topic* topic = SequenceTopic(e.participant);
  dds::DataReaderQos qos = e.subscriber->get_default_datareader_qos();
  NothingLost(&qos);
  impl->reader = topic ? e.subscriber->create_datareader(topic, qos, impl.get()) : nullptr;
  if (impl->reader == nullptr) {
    *error = "transport: cannot create the sequence reader";
    return nullptr;
  }
  return std::unique_ptr<SequenceSubscriber>(new SequenceSubscriber(std::move(impl)));
}

const Rejections& SequenceSubscriber::rejections() const { return impl_->rejections; }

std::map<uint32_t, int64_t> SequenceSubscriber::received() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->received;
}

}  // namespace lsnav::common
