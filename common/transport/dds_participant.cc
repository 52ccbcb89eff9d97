#include "common/transport/dds_participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "common/config/security_keys.h"
#include "common/transport/dds_drops.h"
#include "common/transport/dds_entities.h"

namespace lsnav::common {

using eprosima::fastdds::dds::DomainParticipantFactory;

namespace {
// The RTPS port mapping leaves room for ids 0..119 per domain.
constexpr int kMaxParticipantId = 119;
constexpr int kParticipantIdAttempts = 8;
// With initial peers every process takes an id below this, and each peer is announced
// to on this many ports per listed host (one per id).
constexpr int kInitialPeersIdRange = 24;
// The participant's listener takes no entity statuses: with any, Fast DDS would hand it
// (not the readers' own listeners) their data-available events.
const eprosima::fastdds::dds::StatusMask kNoStatuses = eprosima::fastdds::dds::StatusMask::none();

// Every lsnav process holds one participant, so Fast DDS's intraprocess shortcut only ever
// joins participants of one test process. On 2.9.1 that shortcut lost reliable samples:
// the writes after the first to land never arrived nor were acknowledged, in 6 of 150
// runs of ActorReportChannel under load (0 of 350 with it off). Off, tests take the
// transport path the processes do. Process-wide, so set before the first participant.
void SendEvenWithinTheProcessThroughTheTransport() {
  static std::once_flag once;
  std::call_once(once, [] {
    eprosima::fastrtps::LibrarySettingsAttributes settings =
        eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings();
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  });
}

// Fast DDS reports a peer it refuses (no credentials, another CA) only as a warning
// repeated every second; this says it once per peer and counts it among the drops.
class AuthenticationListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!refused_.insert(info.guid.guidPrefix).second) return;
    DdsDrops::Count("unauthenticated participant");
    spdlog::warn("DDS Security refused participant {} (no valid credentials)", ToString(info.guid.guidPrefix));
  }

 private:
  static std::string ToString(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
    std::string text;
    for (auto byte : prefix.value) text += fmt::format("{:02x}", byte);
    return text;
  }
  std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> refused_;
};

// Participant ids this process holds, per domain. Fast DDS refuses an id one of the
// process's own participants holds, and with DDS Security on, a process that had such a
// refused attempt crashed later (2 of 20 runs of tests/security_test.cc, each after
// "RTPSParticipant with the same ID already exists"), so ids are never retried in-process.
class ProcessParticipantIds {
 public:
  // A random id in [0, max_id] that no participant of this process holds on `domain`,
  // or -1 if all are held.
  static int Pick(int domain, int max_id, std::mt19937* random) {
    std::lock_guard<std::mutex> lock(mutex());
    std::vector<int> free;
    for (int id = 0; id <= max_id; ++id) {
      if (!held().count({domain, id})) free.push_back(id);
    }
    if (free.empty()) return -1;
    return free[std::uniform_int_distribution<size_t>(0, free.size() - 1)(*random)];
  }
  static void Hold(int domain, int id) {
    std::lock_guard<std::mutex> lock(mutex());
    held().insert({domain, id});
  }
  static void Release(int domain, int id) {
    std::lock_guard<std::mutex> lock(mutex());
    held().erase({domain, id});
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::set<std::pair<int, int>>& held() {
    static std::set<std::pair<int, int>> ids;
    return ids;
  }
};

// The plugins take "file://" plus an absolute path (FACTS.md: "file:/x" is refused), and
// report a missing or unreadable file only as a generic initialisation error: check each
// one first, so the error names the field.
bool SecurityFileUri(const std::string& field, const std::string& path, std::string* uri, std::string* error) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  if (path.empty() || ec || !std::ifstream(absolute).good()) {
    *error = "transport.security." + field + ": cannot read '" + path + "'";
    return false;
  }
  *uri = "file://" + absolute.lexically_normal().string();
  return true;
}

// DDS Security's builtin plugins on `qos`: authentication by the CA's certificates,
// access control by the signed governance and permissions, AES-GCM encryption.
bool EnableSecurity(const proto::SecurityOptions& options, eprosima::fastdds::dds::DomainParticipantQos* qos,
                    std::string* error) {
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.", access = "dds.sec.access.builtin.Access-Permissions.";
  std::map<std::string, std::string> uri;  // by SecurityOptions field
  for (const auto& [field, path] : SecurityFiles(options)) {
    if (!SecurityFileUri(field, path, &uri[field], error)) return false;
  }
  auto& properties = qos->properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back(auth + "identity_ca", uri["identity_ca"]);
  properties.emplace_back(auth + "identity_certificate", uri["certificate"]);
  properties.emplace_back(auth + "private_key", uri["private_key"]);
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back(access + "permissions_ca", uri["identity_ca"]);
  properties.emplace_back(access + "governance", uri["governance"]);
  properties.emplace_back(access + "permissions", uri["permissions"]);
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return true;
}
}  // namespace

DdsParticipant::DdsParticipant(std::unique_ptr<Entities> entities, std::string experiment_id)
    : entities_(std::move(entities)), experiment_id_(std::move(experiment_id)),
      session_((static_cast<uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}()) {}

std::unique_ptr<DdsParticipant> DdsParticipant::Create(const proto::TransportOptions& options,
                                                       const std::string& experiment_id, const std::string& name,
                                                       std::string* error, const std::string& partition) {
  DdsDrops::Install();
  SendEvenWithinTheProcessThroughTheTransport();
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
    if (!options.initial_peers().empty()) udp->maxInitialPeersRange = kInitialPeersIdRange;
    qos.transport().user_transports.push_back(udp);
  }
  // Announced to by unicast on every participant id's port (the port is left 0 for Fast
  // DDS to fill in from the domain, per id up to the range above).
  for (const std::string& address : options.initial_peers()) {
    eprosima::fastrtps::rtps::Locator_t peer;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, address);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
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
  if (options.has_security() && !EnableSecurity(options.security(), &qos, error)) return nullptr;
  auto entities = std::make_unique<Entities>();
  entities->listener = std::make_unique<AuthenticationListener>();
  // A random participant id rather than the lowest free one: a process restarted after
  // SIGKILL would otherwise take the dead one's id and its shared-memory port, which the
  // peers keep writing to until the dead one's lease ends (measured: a restarted actor
  // got weights 2.2 s after spawn instead of 0.8 s). A taken id fails; try another.
  // Shared memory alone discovers through the low ids' well-known ports, so it keeps them.
  std::mt19937 pick(std::random_device{}());
  const int attempts = options.kind() == proto::SHM_ONLY ? 0 : kParticipantIdAttempts;
  const int max_id = options.initial_peers().empty() ? kMaxParticipantId : kInitialPeersIdRange - 1;
  for (int attempt = 0; attempt < attempts && entities->participant == nullptr; ++attempt) {
    const int id = ProcessParticipantIds::Pick(options.domain_id(), max_id, &pick);
    if (id < 0) break;
    qos.wire_protocol().participant_id = id;
    entities->participant = factory->create_participant(options.domain_id(), qos, entities->listener.get(), kNoStatuses);
    if (entities->participant != nullptr) {
      ProcessParticipantIds::Hold(options.domain_id(), id);
      entities->domain_id = options.domain_id();
      entities->participant_id = id;
    }
  }
  if (entities->participant == nullptr && attempts == 0) {
    entities->participant = factory->create_participant(options.domain_id(), qos, entities->listener.get(), kNoStatuses);
  }
  if (entities->participant == nullptr) {
    *error = "transport: Fast DDS could not create a participant on domain " + std::to_string(options.domain_id());
    // Fast DDS says no more when the plugins refuse what they were given (FACTS.md).
    if (options.has_security()) {
      *error += " with transport.security (expired or mismatched permissions, a subject not in RFC 2253 order, "
                "or a domain outside the governance's)";
    }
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
    if (entities->participant_id >= 0) ProcessParticipantIds::Release(entities->domain_id, entities->participant_id);
    *error = "transport: Fast DDS could not create the publisher or subscriber";
    return nullptr;
  }
  return std::unique_ptr<DdsParticipant>(new DdsParticipant(std::move(entities), experiment_id));
}

DdsParticipant::~DdsParticipant() {
  if (entities_ && entities_->participant != nullptr) {
    entities_->participant->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(entities_->participant);
    if (entities_->participant_id >= 0) ProcessParticipantIds::Release(entities_->domain_id, entities_->participant_id);
  }
}

}  // namespace lsnav::common
