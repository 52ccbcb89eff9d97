#pragma once

#include <string>

namespace google::protobuf {
class Message;
}

namespace lsnav::common {

// One JSON object for a result message, with the .proto field names and every field
// printed (zeros included), as `--json` outputs promise.
std::string ToJson(const google::protobuf::Message& message);

// `message` as ToJson on one line, written atomically (status files are read while
// their writer runs). False with a one-line `error`.
bool WriteJsonFile(const std::string& path, const google::protobuf::Message& message, std::string* error);
// Parses a file WriteJsonFile wrote; false if it is missing or not such a message.
bool ReadJsonFile(const std::string& path, google::protobuf::Message* message);

}  // namespace lsnav::common
