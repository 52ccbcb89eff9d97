#pragma once

// Internal to common/transport: the payload fields of the sequence and episode samples,
// filled in one place for every writer of them (the channels and the test peer).
#include "common/rl/sequence.h"
#include "lsnav/dds/episode_stats.h"
#include "lsnav/dds/sample_limits.h"
#include "lsnav/dds/sequence.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::common {

// Everything of `s` but the header (experiment, schema, layout, actor, session, number).
inline void FillSequenceBody(const Sequence& s, lsnav::dds::SequenceSample* sample) {
  sample->policy_version(s.policy_version);
  sample->length(static_cast<uint32_t>(s.length));
  sample->observation_size(static_cast<uint32_t>(s.observation_size));
  sample->observations(s.observations);
  sample->actions(std::vector<int32_t>(s.actions.begin(), s.actions.end()));
  sample->rewards(s.rewards);
  sample->discounts(s.discounts);
  sample->valid(s.valid);
  sample->initial_h(s.initial_h);
  sample->initial_c(s.initial_c);
  sample->priority(s.priority);
  sample->starts_episode(s.starts_episode);
}

// The record, serialized, into `sample`; false if it is larger than the type allows.
inline bool FillEpisodeRecord(const proto::EpisodeRecord& r, lsnav::dds::EpisodeStats* sample) {
  const std::string bytes = r.SerializeAsString();
  if (bytes.size() > lsnav::dds::MAX_EPISODE_RECORD_BYTES) return false;
  sample->record(std::vector<uint8_t>(bytes.begin(), bytes.end()));
  return true;
}

}  // namespace lsnav::common
