#include "common/config/experiment_config.h"

#include "common/config/config_override.h"
#include "common/config/config_validator.h"
#include "common/config/data_path.h"
#include "common/config/message_sanity.h"
#include "common/config/text_proto_file.h"

namespace lsnav::common {
namespace {

constexpr int kMaxBaseDepth = 8;

// Clears in `base` the repeated fields `top` sets, so that reading top's text over base
// replaces them instead of appending to them.
void ClearRepeatedFieldsSetIn(const google::protobuf::Message& top, google::protobuf::Message* base) {
  std::vector<const google::protobuf::FieldDescriptor*> fields;
  top.GetReflection()->ListFields(top, &fields);
  for (const google::protobuf::FieldDescriptor* field : fields) {
    if (field->is_repeated()) {
      base->GetReflection()->ClearField(base, field);
    } else if (field->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) {
      ClearRepeatedFieldsSetIn(top.GetReflection()->GetMessage(top, field),
                               base->GetReflection()->MutableMessage(base, field));
    }
  }
}

// Without detour starts their radius and bounds shape nothing. They are dropped wherever a
// file or the overrides leave the fraction at 0, so that an experiment can turn the
// curriculum off over a base that has it and still be the config, with the one hash, it
// was before the base had it; an experiment over that one which turns the curriculum on
// again starts from the unset bounds (an optional field cannot be unset in text).
void DropDetourShapeWithoutDetourStarts(proto::ActorOptions* actor) {
  if (actor->detour_start_fraction() > 0) return;
  actor->clear_detour_start_radius_m();
  actor->clear_detour_min_extra_m();
  actor->clear_detour_max_extra_m();
}

// The file over its bases. Its text is merged into the base, not its parsed message, so
// that a field it sets to its default value ("lost_termination: false") still replaces
// the base's (proto3 does not record that a scalar was set).
bool ReadWithBases(const std::string& path, int depth, proto::ExperimentConfig* config, std::string* error) {
  const std::string resolved = ResolveDataPath(path);
  std::string text;
  proto::ExperimentConfig file;
  if (!ReadConfigText(resolved, &text, error) || !MergeTextProto(text, resolved, &file, error)) return false;
  if (file.base().empty()) {
    *config = std::move(file);
    DropDetourShapeWithoutDetourStarts(config->mutable_actor());
    return true;
  }
  if (depth >= kMaxBaseDepth) {
    *error = path + ": base: more than " + std::to_string(kMaxBaseDepth) + " bases deep (a cycle?)";
    return false;
  }
  if (!ReadWithBases(file.base(), depth + 1, config, error)) return false;
  ClearRepeatedFieldsSetIn(file, config);
  if (!MergeTextProto(text, resolved, config, error)) return false;
  config->clear_base();
  DropDetourShapeWithoutDetourStarts(config->mutable_actor());
  return true;
}

// A training_maps list that names only simulator.map trains as no list does. It is dropped,
// so that the two spellings are one config with one hash: an experiment can train on its
// map alone over a base that lists several (a text-format file cannot set an empty list).
void DropTrainingMapsThatNameOnlyTheMap(proto::SimulatorOptions* simulator) {
  for (const std::string& name : simulator->training_maps()) {
    if (name != simulator->map()) return;
  }
  simulator->clear_training_maps();
}

}  // namespace

bool LoadExperimentConfig(const std::string& path, const std::vector<std::string>& overrides,
                          proto::ExperimentConfig* config, std::string* error) {
  if (!ReadWithBases(path, 0, config, error)) return false;
  for (const std::string& assignment : overrides) {
    if (!ApplyOverride(assignment, config, error)) return false;
  }
  DropTrainingMapsThatNameOnlyTheMap(config->mutable_simulator());
  DropDetourShapeWithoutDetourStarts(config->mutable_actor());
  const std::vector<std::string> problems = ValidateExperimentConfig(*config);
  if (problems.empty()) return true;
  // One line, however many problems: the first few, then how many more.
  *error = JoinProblems(problems);
  return false;
}

}  // namespace lsnav::common
