#include "cli/launch/actor_reports.h"

#include <string>

namespace lsnav::cli::launch {

void AddActorReports(const std::vector<proto::ActorStatus>& actors, proto::TrainingSummary* summary) {
  for (const proto::ActorStatus& status : actors) {
    const std::string id = std::to_string(status.actor_id());
    (*summary->mutable_sequences_sent())[id] = status.sequences_sent();
    (*summary->mutable_actor_weights_versions())[id] = status.weights_version();
    summary->mutable_sequences_received()->insert({id, 0});  // keeps a count the learner has
  }
}

}  // namespace lsnav::cli::launch
