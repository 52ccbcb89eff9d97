#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

// A trained policy outside its run: what `lsnav eval` reads and what models/ ships.
// Both a run's checkpoint.pt and its model.pt hold one; model.pt is the checkpoint
// without the target network and the optimiser state (Trainer::SaveModel).
struct PolicyFile {
  proto::NetworkOptions network;  // the layout it was trained with, from the file itself
  std::vector<float> weights;     // the online network, flat in common::NetworkLayout order
  std::string commit;             // provenance (common/config/provenance.h); empty in older files
  std::string config_hash;
};

// Fails with one line naming the file and the problem (unreadable, not an lsnav
// checkpoint, weights that do not match the layout it names).
bool ReadPolicyFile(const std::string& path, PolicyFile* policy, std::string* error);

}  // namespace lsnav::learner
