#pragma once

// Internal to common/transport: the payload fields of the sequence and episode samples,
// filled in one place for every writer of them (the channels and the test peer).
#include "common/rl/sequence.h"
#include "lsnav/dds/episode_stats.h"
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
}

// The record's fields (map name to final error) into `sample`.
inline void FillEpisodeRecord(const proto::EpisodeRecord& r, lsnav::dds::EpisodeStats* sample) {
  sample->map_name(r.map());
  sample->scenario(r.scenario());
  sample->seed(r.seed());
  sample->outcome(static_cast<uint32_t>(r.outcome()));
  sample->steps(static_cast<uint32_t>(r.steps()));
  sample->episode_return(r.episode_return());
  sample->path_length_m(r.path_length_m());
  sample->shortest_path_m(r.shortest_path_m());
  sample->spl(r.spl());
  sample->max_log10_det(r.max_log10_det());
  sample->mean_log10_det(r.mean_log10_det());
  sample->unsafe_steps(static_cast<uint32_t>(r.unsafe_steps()));
  sample->entered_unsafe(r.entered_unsafe());
  sample->final_position_error_m(r.final_position_error_m());
}

}  // namespace lsnav::common
