#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/peers/pending_episodes.h"
#include "common/rl/episode_check.h"
#include "common/transport/dds_participant.h"
#include "common/transport/rejections.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::common {

// Actor -> learner, on "lsnav_episode_stats": one record per finished episode. RELIABLE +
// KEEP_ALL with finite limits, like the sequences: the learner's success rate, and so its
// target-success budget, must not miss episodes. A few records per second never fill it.
class EpisodeStatsPublisher {
 public:
  static std::unique_ptr<EpisodeStatsPublisher> Create(DdsParticipant* participant, uint32_t actor_id,
                                                       std::string* error);
  ~EpisodeStatsPublisher();
  bool Publish(const proto::EpisodeRecord& record);
  // Readers currently matched (records written with none are not kept for later).
  int matched() const;

 private:
  struct Impl;
  explicit EpisodeStatsPublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The learner's end: hands each record within `limits` to `sink`, with where it came
// from, on Fast DDS's listener thread (the sink must be quick). Counts the rest by
// reason: experiment_id, schema_version, or the field EpisodeRejection names.
class EpisodeStatsSubscriber {
 public:
  using Sink = std::function<void(const EpisodeOrigin&, const proto::EpisodeRecord&)>;
  static std::unique_ptr<EpisodeStatsSubscriber> Create(DdsParticipant* participant, const EpisodeLimits& limits,
                                                        Sink sink, std::string* error);
  ~EpisodeStatsSubscriber();
  const Rejections& rejections() const;

 private:
  struct Impl;
  explicit EpisodeStatsSubscriber(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::common
