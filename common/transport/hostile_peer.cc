#include "common/transport/hostile_peer.h"

#include <cstring>
#include <map>
#include <mutex>

#include "common/transport/dds_entities.h"
#include "common/transport/sample_fields.h"
#include "common/transport/schema_version.h"
#include "lsnav/dds/episode_statsPubSubTypes.h"
#include "lsnav/dds/ingest_progressPubSubTypes.h"
#include "lsnav/dds/sequencePubSubTypes.h"
#include "lsnav/dds/weightsPubSubTypes.h"

namespace lsnav::common {
namespace dds = eprosima::fastdds::dds;
namespace {

// Raw bytes under the sequence type's name: Fast DDS 2.9 matches types by name alone.
class RawSequenceType : public dds::TopicDataType {
 public:
  RawSequenceType() {
    setName("lsnav::dds::SequenceSample");
    m_typeSize = 1 << 20;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<std::vector<uint8_t>*>(data);
    if (bytes->size() + 4 > payload->max_size) return false;
    payload->data[0] = 0;
    payload->data[1] = 1;  // CDR little endian
    payload->data[2] = payload->data[3] = 0;
    std::memcpy(payload->data + 4, bytes->data(), bytes->size());
    payload->length = static_cast<uint32_t>(bytes->size() + 4);
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<uint32_t>(static_cast<std::vector<uint8_t>*>(data)->size() + 4); };
  }
  void* createData() override { return new std::vector<uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<uint8_t>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

template <typename Qos>
void Loud(Qos* qos) {
  qos->reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos->history().kind = dds::KEEP_ALL_HISTORY_QOS;
  qos->resource_limits().max_samples = 5000;
  qos->resource_limits().max_samples_per_instance = 5000;
}

}  // namespace

struct HostilePeer::Impl : public dds::DataReaderListener {
  void on_data_available(dds::DataReader* reader) override {
    if (reader == weights_reader) {
      lsnav::dds::Weights w;
      dds::SampleInfo info;
      while (reader->take_next_sample(&w, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        std::lock_guard<std::mutex> lock(mutex);
        learner_session = w.session();
        ++weights_heard[w.session()];
      }
    } else if (reader == sequence_reader) {
      lsnav::dds::SequenceSample s;
      dds::SampleInfo info;
      while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        std::lock_guard<std::mutex> lock(mutex);
        actors[s.session()] = {s.actor_id(), s.session(), s.sequence_number()};
      }
    }
  }

  std::unique_ptr<DdsParticipant> participant;
  std::unique_ptr<DdsParticipant> raw_participant;
  dds::DataWriter* sequences = nullptr;
  dds::DataWriter* raw = nullptr;
  dds::DataWriter* weights = nullptr;
  dds::DataWriter* progress = nullptr;
  dds::DataWriter* episodes = nullptr;
  dds::DataReader* weights_reader = nullptr;
  dds::DataReader* sequence_reader = nullptr;
  mutable std::mutex mutex;
  uint64_t learner_session = 0;
  std::map<uint64_t, int64_t> weights_heard;  // by the sender's session
  std::map<uint64_t, ActorSession> actors;
  std::vector<std::string> refused;
};

HostilePeer::HostilePeer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

HostilePeer::~HostilePeer() {
  if (impl_->weights_reader) impl_->weights_reader->set_listener(nullptr);
  if (impl_->sequence_reader) impl_->sequence_reader->set_listener(nullptr);
}

std::unique_ptr<HostilePeer> HostilePeer::Create(const proto::TransportOptions& transport,
                                                 const std::string& experiment_id, std::string* error,
                                                 const std::string& partition) {
  auto impl = std::make_unique<Impl>();
  impl->participant = DdsParticipant::Create(transport, experiment_id, "hostile-peer", error, partition);
  if (impl->participant == nullptr) return nullptr;
  auto& e = impl->participant->entities();
  impl->sequences = CreateWriter<lsnav::dds::SequenceSamplePubSubType>(e, "lsnav_sequences", Loud<dds::DataWriterQos>);
  impl->weights = CreateWriter<lsnav::dds::WeightsPubSubType>(e, "lsnav_weights", [](dds::DataWriterQos* q) {
    q->reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    q->durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    q->history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q->history().depth = 1;
  });
  impl->progress =
      CreateWriter<lsnav::dds::IngestProgressPubSubType>(e, "lsnav_ingest_progress", Loud<dds::DataWriterQos>);
  impl->episodes = CreateWriter<lsnav::dds::EpisodeStatsPubSubType>(e, "lsnav_episode_stats", Loud<dds::DataWriterQos>);
  impl->weights_reader = CreateReader<lsnav::dds::WeightsPubSubType>(
      e, "lsnav_weights",
      [](dds::DataReaderQos* q) {
        q->reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
        q->durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
        q->history().kind = dds::KEEP_LAST_HISTORY_QOS;
        q->history().depth = 1;
      });
  impl->sequence_reader = CreateReader<lsnav::dds::SequenceSamplePubSubType>(
      e, "lsnav_sequences", [](dds::DataReaderQos* q) { q->reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS; });
  // Listening only once both pointers are set: a callback that ran before could not tell
  // its reader, would take nothing, and Fast DDS would not call it again.
  if (impl->weights_reader) impl->weights_reader->set_listener(impl.get());
  if (impl->sequence_reader) impl->sequence_reader->set_listener(impl.get());
  // The raw writer needs a participant of its own: one participant cannot register two
  // types under one name.
  impl->raw_participant = DdsParticipant::Create(transport, experiment_id, "hostile-raw", error, partition);
  if (impl->raw_participant == nullptr) return nullptr;
  auto& r = impl->raw_participant->entities();
  dds::TypeSupport raw_type(new RawSequenceType());
  raw_type.register_type(r.participant);
  dds::Topic* raw_topic = r.participant->create_topic("lsnav_sequences", raw_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (raw_topic != nullptr) {
    dds::DataWriterQos qos = r.publisher->get_default_datawriter_qos();
    Loud(&qos);
    impl->raw = r.publisher->create_datawriter(raw_topic, qos);
  }
  const std::pair<const char*, const void*> endpoints[] = {
      {"lsnav_sequences writer", impl->sequences},     {"lsnav_sequences raw writer", impl->raw},
      {"lsnav_weights writer", impl->weights},         {"lsnav_ingest_progress writer", impl->progress},
      {"lsnav_episode_stats writer", impl->episodes},  {"lsnav_weights reader", impl->weights_reader},
      {"lsnav_sequences reader", impl->sequence_reader}};
  for (const auto& [name, endpoint] : endpoints) {
    if (endpoint == nullptr) impl->refused.push_back(name);
  }
  // With DDS Security the permissions decide which endpoints exist, which is what a test
  // of them probes; without it, every one must.
  if (!impl->refused.empty() && !transport.has_security()) {
    *error = "hostile peer: cannot create its endpoints";
    return nullptr;
  }
  return std::unique_ptr<HostilePeer>(new HostilePeer(std::move(impl)));
}

bool HostilePeer::SendSequence(const SequenceHeader& h, const Sequence& b) {
  lsnav::dds::SequenceSample s;
  s.experiment_id(h.experiment_id);
  s.schema_version(h.schema_version);
  s.layout_hash(h.layout_hash);
  s.actor_id(h.actor_id);
  s.session(h.session);
  s.sequence_number(h.sequence_number);
  FillSequenceBody(b, &s);
  return impl_->sequences != nullptr && impl_->sequences->write(&s);
}

bool HostilePeer::SendWeights(const std::string& experiment_id, uint64_t layout_hash, uint64_t session,
                              uint64_t version, const std::vector<float>& values) {
  lsnav::dds::Weights w;
  w.experiment_id(experiment_id);
  w.schema_version(kSchemaVersion);
  w.session(session);
  w.version(version);
  w.layout_hash(layout_hash);
  w.values(values);
  return impl_->weights != nullptr && impl_->weights->write(&w);
}

bool HostilePeer::SendProgress(const std::string& experiment_id, uint64_t learner_session,
                               const std::vector<uint64_t>& actor_sessions, const std::vector<uint64_t>& taken) {
  lsnav::dds::IngestProgress p;
  p.experiment_id(experiment_id);
  p.schema_version(kSchemaVersion);
  p.learner_session(learner_session);
  p.actor_sessions(actor_sessions);
  p.taken(taken);
  return impl_->progress != nullptr && impl_->progress->write(&p);
}

bool HostilePeer::SendEpisode(const std::string& experiment_id, uint32_t actor_id, uint64_t session,
                              const proto::EpisodeRecord& r) {
  lsnav::dds::EpisodeStats s;
  s.experiment_id(experiment_id);
  s.schema_version(kSchemaVersion);
  s.actor_id(actor_id);
  s.session(session);
  return impl_->episodes != nullptr && FillEpisodeRecord(r, &s) && impl_->episodes->write(&s);
}

bool HostilePeer::SendRawSequence(const std::vector<uint8_t>& cdr) {
  if (impl_->raw == nullptr) return false;
  std::vector<uint8_t> copy = cdr;
  return impl_->raw->write(&copy);
}

bool HostilePeer::AddSilentSequenceReader() {
  auto* reader = CreateReader<lsnav::dds::SequenceSamplePubSubType>(
      impl_->participant->entities(), "lsnav_sequences", [](dds::DataReaderQos* q) { ReliableKeepAll(q, 8); });
  return reader != nullptr;
}

uint64_t HostilePeer::LearnerSession() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->learner_session;
}

std::map<uint64_t, int64_t> HostilePeer::WeightsHeardBySession() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->weights_heard;
}

const std::vector<std::string>& HostilePeer::RefusedEndpoints() const { return impl_->refused; }

std::vector<HostilePeer::ActorSession> HostilePeer::ActorSessions() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<ActorSession> out;
  for (const auto& [session, a] : impl_->actors) out.push_back(a);
  return out;
}

int HostilePeer::HeardWriters() const {
  int n = 0;
  for (dds::DataReader* r : {impl_->weights_reader, impl_->sequence_reader}) {
    if (r == nullptr) continue;
    dds::SubscriptionMatchedStatus status;
    r->get_subscription_matched_status(status);
    n += status.current_count;
  }
  return n;
}

int HostilePeer::Matched(Topic topic) const {
  dds::DataWriter* writers[] = {impl_->sequences, impl_->raw, impl_->weights, impl_->progress, impl_->episodes};
  dds::DataWriter* writer = writers[static_cast<int>(topic)];
  if (writer == nullptr) return 0;
  dds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

}  // namespace lsnav::common
