#pragma once

// Internal to common/transport: the Fast DDS objects a DdsParticipant owns.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <memory>

#include "common/transport/dds_drops.h"
#include "common/transport/dds_participant.h"

namespace lsnav::common {

struct DdsParticipant::Entities {
  // Outlives the participant it listens to (declared first, destroyed last).
  std::unique_ptr<eprosima::fastdds::dds::DomainParticipantListener> listener;
  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  eprosima::fastdds::dds::Publisher* publisher = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber = nullptr;
  // The id this process holds while the participant lives (-1: Fast DDS chose it).
  int domain_id = 0;
  int participant_id = -1;
};

// A generated type support whose failures to deserialize are counted (DdsDrops
// "malformed") and never escape as exceptions: a truncated sample or a string length of
// 0xFFFFFFFF is dropped, whatever Fast CDR throws for it.
template <typename PubSubType>
class CountingTypeSupport : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (PubSubType::deserialize(payload, data)) return true;
    } catch (...) {
    }
    DdsDrops::Count("malformed");
    return false;
  }
};

// The participant's topic `name` of the generated type PubSubType, registering the type
// on first use (a writer and a reader in one participant share it). nullptr on failure.
template <typename PubSubType>
eprosima::fastdds::dds::Topic* FindOrCreateTopic(eprosima::fastdds::dds::DomainParticipant* participant,
                                                 const char* name) {
  namespace dds = eprosima::fastdds::dds;
  if (auto* existing = dynamic_cast<dds::Topic*>(participant->lookup_topicdescription(name))) return existing;
  dds::TypeSupport type(new CountingTypeSupport<PubSubType>());
  type.register_type(participant);
  return participant->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
}

// A writer of PubSubType on topic `name`, with the publisher's default QoS as changed by
// `set_qos` (so XML profiles still apply to what the channel leaves alone), and an
// optional listener. nullptr on failure.
template <typename PubSubType, typename SetQos>
eprosima::fastdds::dds::DataWriter* CreateWriter(DdsParticipant::Entities& e, const char* name, SetQos set_qos,
                                                 eprosima::fastdds::dds::DataWriterListener* listener = nullptr) {
  eprosima::fastdds::dds::Topic* topic = FindOrCreateTopic<PubSubType>(e.participant, name);
  if (topic == nullptr) return nullptr;
  eprosima::fastdds::dds::DataWriterQos qos = e.publisher->get_default_datawriter_qos();
  set_qos(&qos);
  return e.publisher->create_datawriter(topic, qos, listener);
}

// The same for a reader, with an optional listener. Its payloads are preallocated at the
// type's maximum size (idl/sample_limits.idl) and never grown, so Fast DDS refuses a
// bigger sample on arrival instead of taking it into memory; only a few are allocated up
// front, the rest as the history needs them.
template <typename PubSubType, typename SetQos>
eprosima::fastdds::dds::DataReader* CreateReader(DdsParticipant::Entities& e, const char* name, SetQos set_qos,
                                                 eprosima::fastdds::dds::DataReaderListener* listener = nullptr) {
  eprosima::fastdds::dds::Topic* topic = FindOrCreateTopic<PubSubType>(e.participant, name);
  if (topic == nullptr) return nullptr;
  eprosima::fastdds::dds::DataReaderQos qos = e.subscriber->get_default_datareader_qos();
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
  qos.resource_limits().allocated_samples = 1;
  qos.resource_limits().extra_samples = 1;
  set_qos(&qos);
  return e.subscriber->create_datareader(topic, qos, listener);
}

// A stable 64-bit id of the DDS writer a sample came from (its GUID, hashed): what ties a
// session id, which any peer can copy, to the one writer that first used it.
// FNV-1a of the first `bytes` of a GUID handle.
inline uint64_t HashGuid(const eprosima::fastdds::dds::InstanceHandle_t& handle, int bytes) {
  uint64_t hash = 1469598103934665603ull;
  for (int i = 0; i < bytes; ++i) hash = (hash ^ handle.value[i]) * 1099511628211ull;
  return hash;
}
inline uint64_t WriterId(const eprosima::fastdds::dds::InstanceHandle_t& publication) {
  return HashGuid(publication, 16);
}
inline uint64_t WriterId(const eprosima::fastdds::dds::SampleInfo& info) { return WriterId(info.publication_handle); }

// The same for an endpoint's participant (the GUID's 12-byte prefix): one process's
// writers and readers of different topics share it.
inline uint64_t ParticipantId(const eprosima::fastdds::dds::InstanceHandle_t& endpoint) {
  return HashGuid(endpoint, 12);
}
inline uint64_t ParticipantId(const eprosima::fastdds::dds::SampleInfo& info) {
  return ParticipantId(info.publication_handle);
}

// RELIABLE + KEEP_ALL bounded to `max_samples`: a full history makes write() block (and
// the reader stop acknowledging) rather than drop anything, so a slow consumer slows the
// producer. Fast DDS's unbounded default would grow without limit instead.
template <typename Qos>
void ReliableKeepAll(Qos* qos, int max_samples) {
  qos->reliability().kind = eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  qos->history().kind = eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
  qos->resource_limits().max_samples = max_samples;
  qos->resource_limits().max_instances = 1;
  qos->resource_limits().max_samples_per_instance = max_samples;
}

// RELIABLE + KEEP_LAST(depth): the oldest sample is replaced once `depth` are unacknowledged,
// so no reader can hold the writer back.
template <typename Qos>
void ReliableKeepLast(Qos* qos, int depth) {
  qos->reliability().kind = eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  qos->history().kind = eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS;
  qos->history().depth = depth;
  qos->resource_limits().max_samples = depth;
  qos->resource_limits().max_instances = 1;
  qos->resource_limits().max_samples_per_instance = depth;
}

}  // namespace lsnav::common
