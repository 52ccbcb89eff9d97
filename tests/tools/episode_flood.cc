// Test tool: floods a run's episode-stats topic with well-formed records, as fast as
// Fast DDS takes them, until it is killed. The shutdown test kills it while the
// learner's stats listener is still being called.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/transport/hostile_peer.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: episode_flood DOMAIN EXPERIMENT_ID\n");
    return 2;
  }
  lsnav::proto::TransportOptions transport;
  transport.set_domain_id(std::atoi(argv[1]));
  transport.set_kind(lsnav::proto::SHM_AND_UDP);
  transport.set_shm_segment_size_bytes(8 << 20);
  transport.set_socket_buffer_bytes(4 << 20);
  transport.add_udp_interfaces("127.0.0.1");
  std::string error;
  auto peer = lsnav::common::HostilePeer::Create(transport, argv[2], &error);
  if (peer == nullptr) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  lsnav::proto::EpisodeRecord record;
  record.set_map("train");
  record.set_outcome(lsnav::proto::SUCCESS);
  record.set_steps(40);
  record.set_path_length_m(4);
  record.set_shortest_path_m(4);
  record.set_spl(1);
  std::fprintf(stderr, "flooding\n");
  for (uint64_t session = 1;; ++session) peer->SendEpisode(argv[2], 5, 1000 + session % 64, record);
}
