#pragma once

// Real lsnav-learner and lsnav-actor processes over real Fast DDS, shared memory plus UDP
// on 127.0.0.1 only, on a domain and partition of this test process: the fixture of the
// distributed and DDS Security tests. CTest runs these alone (RUN_SERIAL), so their
// timings are the system's and not a neighbour's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/launch/child_process.h"
#include "common/cli/json_output.h"
#include "common/rl/sequence.h"
#include "common/rl/sequence_check.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"
#include "tests/temp_path.h"

namespace lsnav::tests {

using cli::launch::ChildProcess;

inline const int kDomain = 20 + getpid() % 80;

inline std::string Experiment() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return "d" + std::to_string(getpid()) + "_" + std::to_string(std::hash<std::string>()(test) % 100000);
}

// The shipped config, kept on loopback and on this test's domain and partition.
inline std::vector<std::string> Overrides(const std::string& experiment) {
  return {"--set", "transport.udp_interfaces=127.0.0.1", "--set", "transport.domain_id=" + std::to_string(kDomain),
          "--set", "experiment_id=" + experiment};
}

// The runs' transport, for a peer of the test's own: SHM + UDP on 127.0.0.1, this domain.
inline proto::TransportOptions LoopbackTransport() {
  proto::TransportOptions transport;
  transport.set_domain_id(kDomain);
  transport.set_kind(proto::SHM_AND_UDP);
  transport.set_shm_segment_size_bytes(8 << 20);
  transport.set_socket_buffer_bytes(4 << 20);
  transport.add_udp_interfaces("127.0.0.1");
  return transport;
}

// A sequence of this shape as an honest actor would send it.
inline common::Sequence HonestSequence(const common::SequenceShape& shape) {
  common::Sequence s;
  s.length = shape.length;
  s.observation_size = shape.observation_size;
  s.observations.assign((shape.length + 1) * shape.observation_size, 0.5f);
  s.actions.assign(shape.length, 1);
  s.rewards.assign(shape.length, 0.1f);
  s.discounts.assign(shape.length, 1);
  s.valid.assign(shape.length, 1);
  s.initial_h.assign(shape.hidden_size, 0);
  s.initial_c.assign(shape.hidden_size, 0);
  return s;
}

class Distributed : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TempPath("run");
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    for (auto& child : children_) child->Signal(SIGKILL);
    children_.clear();
    std::filesystem::remove_all(dir_);
  }

  ChildProcess* Learner(const std::vector<std::string>& extra, const std::string& log = "learner.log") {
    std::vector<std::string> args = {LSNAV_LEARNER_BIN, "--config", "configs/paper.textproto", "--out", dir_,
                                     "--minutes", "3", "--drain-timeout", "2"};
    for (const auto& a : Overrides(experiment_)) args.push_back(a);
    for (const auto& a : extra) args.push_back(a);
    return Spawn("learner", args, log);
  }
  ChildProcess* Actor(int id, int of, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {LSNAV_ACTOR_BIN, "--config", "configs/paper.textproto", "--actor-id",
                                     std::to_string(id), "--num-actors", std::to_string(of), "--status",
                                     ActorStatusPath(id)};
    for (const auto& a : Overrides(experiment_)) args.push_back(a);
    for (const auto& a : extra) args.push_back(a);
    return Spawn("actor", args, "actor_" + std::to_string(id) + ".log");
  }
  ChildProcess* Spawn(const std::string& name, const std::vector<std::string>& args, const std::string& log) {
    std::string error;
    auto child = ChildProcess::Spawn(name, args, dir_ + "/" + log, &error);
    EXPECT_NE(child, nullptr) << error;
    children_.push_back(std::move(child));
    return children_.back().get();
  }
  std::string ActorStatusPath(int id) const { return dir_ + "/actor_" + std::to_string(id) + ".json"; }
  proto::ActorStatus ActorStatus(int id) const {
    proto::ActorStatus status;
    common::ReadJsonFile(ActorStatusPath(id), &status);
    return status;
  }
  proto::LearnerStatus LearnerStatus() const {
    proto::LearnerStatus status;
    common::ReadJsonFile(dir_ + "/status.json", &status);
    return status;
  }
  std::string Log(const std::string& name) const {
    std::ifstream in(dir_ + "/" + name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::string dir_;
  std::string experiment_ = Experiment();
  std::vector<std::unique_ptr<ChildProcess>> children_;
};

}  // namespace lsnav::tests
