#pragma once

#include <string>

namespace google::protobuf {
class Message;
}

namespace lsnav::common {

// One JSON object for a result message, with the .proto field names and every field
// printed (zeros included), as `--json` outputs promise.
std::string ToJson(const google::protobuf::Message& message);

}  // namespace lsnav::common
