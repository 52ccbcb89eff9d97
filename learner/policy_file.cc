#include "learner/policy_file.h"

#include <google/protobuf/text_format.h>
#include <torch/torch.h>

#include "common/config/config_validator.h"
#include "common/nn/network_layout.h"
#include "learner/q_network.h"
#include "learner/torch_error.h"

namespace lsnav::learner {
namespace {

std::string ReadString(torch::serialize::InputArchive& archive, const std::string& key) {
  c10::IValue value;
  return archive.try_read(key, value) && value.isString() ? value.toStringRef() : "";
}

}  // namespace

bool ReadPolicyFile(const std::string& path, PolicyFile* policy, std::string* error) {
  const std::string prefix = path + ": not a readable lsnav checkpoint (";
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    proto::ExperimentConfig config;
    if (!google::protobuf::TextFormat::ParseFromString(ReadString(archive, "config"), &config) ||
        !config.has_network()) {
      *error = prefix + "no network options in it)";
      return false;
    }
    // The file decides the network's sizes: a hostile or damaged one must not allocate
    // whatever it says, so its config passes the same checks as a config file.
    const std::vector<std::string> problems = common::ValidateExperimentConfig(config);
    if (!problems.empty()) {
      *error = prefix + "its config: " + problems.front() + ")";
      return false;
    }
    const common::NetworkLayout layout(config.network());
    torch::Tensor hash;
    archive.read("layout_hash", hash);
    if (static_cast<uint64_t>(hash.item<int64_t>()) != layout.hash()) {
      *error = prefix + "its weights are not for the network it names)";
      return false;
    }
    QNetwork network(config.network());
    torch::serialize::InputArchive online;
    archive.read("online", online);
    network->load(online);
    policy->network = config.network();
    policy->weights = network->ToFlat(layout);
    policy->commit = ReadString(archive, "commit");
    policy->config_hash = ReadString(archive, "config_hash");
  } catch (const c10::Error& e) {
    *error = prefix + OneLine(e.what_without_backtrace()) + ")";
    return false;
  } catch (const std::exception& e) {  // torch's script reader throws its own
    *error = prefix + OneLine(e.what()) + ")";
    return false;
  }
  return true;
}

}  // namespace lsnav::learner
