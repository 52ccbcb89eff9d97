#include "common/transport/dds_participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "common/transport/dds_drops.h"
#include "common/transport/dds_entities.h"

namespace lsnav::common {

using eprosima::fastdds::dds::DomainParticipantFactory;

namespace {
// The RTPS port mapping leaves room for ids 0..119 per domain.
constexpr int kMaxParticipantId = 119;
constexpr int kParticipantIdAttempts = 8;
}  // namespace

DdsParticipant::DdsParticipant(std::unique_ptr<Entities> entities, std::string experiment_id)
    : entities_(std::move(entities)), experiment_id_(std::move(experiment_id)),
      session_((static_cast<uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}()) {}

std::unique_ptr<DdsParticipant> DdsParticipant::Create(const proto::TransportOptions& options,
                                                       const std::string& experiment_id, const std::string& name,
                                                       std::string* error, const std::string& partition) {
  DdsDrops::Install();
  const std::string partition_name = partition.empty() ? experiment_id : partition;
  auto* factory = DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(name);
  // A peer that dies without saying goodbye (SIGKILL) is dropped after the lease; the
  // default 20 s would keep actors writing to a dead learner for that long. A restarted
  // actor was matched only at the learner's next periodic announcement (measured: ~1 s
  // after start with a 1 s period), hence announcements every 250 ms: a few small
  // packets per second per process.
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(4, 0);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(0, 250 * 1000 * 1000);
  qos.transport().use_builtin_transports = false;
  if (options.kind() != proto::UDP_ONLY) {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(static_cast<uint32_t>(options.shm_segment_size_bytes()));
    qos.transport().user_transports.push_back(shm);
  }
  if (options.kind() != proto::SHM_ONLY) {
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->sendBufferSize = static_cast<uint32_t>(options.socket_buffer_bytes());
    udp->receiveBufferSize = static_cast<uint32_t>(options.socket_buffer_bytes());
    for (const std::string& address : options.udp_interfaces()) udp->interfaceWhiteList.push_back(address);
    // Measured on Fast DDS 2.9.1 (tests/multihost_test.sh): a discovery-server client
    // whose whitelist lacks the loopback interface never matches anyone, though its
    // server and peers are reachable on the listed address. Loopback never leaves the
    // host, so adding it keeps the whitelist's point: no other network interface.
    const bool has_loopback = std::find(options.udp_interfaces().begin(), options.udp_interfaces().end(),
                                        std::string("127.0.0.1")) != options.udp_interfaces().end();
    if (!options.discovery_server().empty() && !options.udp_interfaces().empty() && !has_loopback) {
      udp->interfaceWhiteList.push_back("127.0.0.1");
    }
    qos.transport().user_transports.push_back(udp);
  }
  // A client of the discovery servers named (where multicast does not pass), set on this
  // participant's QoS rather than through the process-wide ROS_DISCOVERY_SERVER. Fast
  // DDS's own parser of that variable's format reads the list, so a server's position
  // in it is its id and its GUID prefix is the one `fastdds discovery -i ID` uses.
  if (!options.discovery_server().empty()) {
    eprosima::fastdds::rtps::RemoteServerList_t servers;
    if (!eprosima::fastdds::rtps::load_environment_server_info(options.discovery_server(), servers)) {
      *error = "transport.discovery_server: Fast DDS cannot use '" + options.discovery_server() +
               "' (host:port[;host:port...])";
      return nullptr;
    }
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers = servers;
  }
  auto entities = std::make_unique<Entities>();
  // A random participant id rather than the lowest free one: a process restarted after
  // SIGKILL would otherwise take the dead one's id and its shared-memory port, which the
  // peers keep writing to until the dead one's lease ends (measured: a restarted actor
  // got weights 2.2 s after spawn instead of 0.8 s). A taken id fails; try another.
  // Shared memory alone discovers through the low ids' well-known ports, so it keeps them.
  std::mt19937 pick(std::random_device{}());
  const int attempts = options.kind() == proto::SHM_ONLY ? 0 : kParticipantIdAttempts;
  for (int attempt = 0; attempt < attempts && entities->participant == nullptr; ++attempt) {
    qos.wire_protocol().participant_id = std::uniform_int_distribution<int>(0, kMaxParticipantId)(pick);
    entities->participant = factory->create_participant(options.domain_id(), qos);
  }
  if (entities->participant == nullptr && attempts == 0) {
    entities->participant = factory->create_participant(options.domain_id(), qos);
  }
  if (entities->participant == nullptr) {
    *error = "transport: Fast DDS could not create a participant on domain " + std::to_string(options.domain_id());
    return nullptr;
  }
  eprosima::fastdds::dds::PublisherQos publisher_qos = entities->participant->get_default_publisher_qos();
  publisher_qos.partition().push_back(partition_name.c_str());
  eprosima::fastdds::dds::SubscriberQos subscriber_qos = entities->participant->get_default_subscriber_qos();
  subscriber_qos.partition().push_back(partition_name.c_str());
  entities->publisher = entities->participant->create_publisher(publisher_qos);
  entities->subscriber = entities->participant->create_subscriber(subscriber_qos);
  if (entities->publisher == nullptr || entities->subscriber == nullptr) {
    entities->participant->delete_contained_entities();
    factory->delete_participant(entities->participant);
    *error = "transport: Fast DDS could not create the publisher or subscriber";
    return nullptr;
  }
  return std::unique_ptr<DdsParticipant>(new DdsParticipant(std::move(entities), experiment_id));
}

DdsParticipant::~DdsParticipant() {
  if (entities_ && entities_->participant != nullptr) {
    entities_->participant->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(entities_->participant);
  }
}

}  // namespace lsnav::common
