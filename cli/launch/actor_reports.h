#pragma once

#include <vector>

#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli::launch {

// Adds what only the actors know to the learner's summary: each actor's sequences sent
// and final weights version, keyed by actor id, and a zero `sequences_received` for an
// actor the learner never heard from (so that sent and received line up key by key).
// The learner's own figures are left as they are.
void AddActorReports(const std::vector<proto::ActorStatus>& actors, proto::TrainingSummary* summary);

}  // namespace lsnav::cli::launch
