#include "common/config/experiment_config.h"

#include "common/config/config_override.h"
#include "common/config/config_validator.h"
#include "common/config/data_path.h"
#include "common/config/message_sanity.h"
#include "common/config/text_proto_file.h"

namespace lsnav::common {

bool LoadExperimentConfig(const std::string& path, const std::vector<std::string>& overrides,
                          proto::ExperimentConfig* config, std::string* error) {
  if (!ReadTextProtoFile(ResolveDataPath(path), config, error)) return false;
  for (const std::string& assignment : overrides) {
    if (!ApplyOverride(assignment, config, error)) return false;
  }
  const std::vector<std::string> problems = ValidateExperimentConfig(*config);
  if (problems.empty()) return true;
  // One line, however many problems: the first few, then how many more.
  *error = JoinProblems(problems);
  return false;
}

}  // namespace lsnav::common
