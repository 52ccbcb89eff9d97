#include "common/cli/json_output.h"

#include <google/protobuf/util/json_util.h>

#include <fstream>
#include <sstream>

#include "common/io/output_file.h"

namespace lsnav::common {

std::string ToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

bool WriteJsonFile(const std::string& path, const google::protobuf::Message& message, std::string* error) {
  return WriteFileAtomically(path, ToJson(message) + "\n", error);
}

bool ReadJsonFile(const std::string& path, google::protobuf::Message* message) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return in && google::protobuf::util::JsonStringToMessage(text.str(), message).ok();
}

}  // namespace lsnav::common
