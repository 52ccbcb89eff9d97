#pragma once

#include <string>

namespace google::protobuf {
class Message;
}

namespace lsnav::common {

// Parses a protobuf text-format file into `message`. On failure returns false and sets
// `error` to one line "FILE:LINE:COLUMN: what", naming an unknown field by its name.
bool ReadTextProtoFile(const std::string& path, google::protobuf::Message* message,
                       std::string* error);

// The whole text of a config or map file (at most 16 MiB); false with one line otherwise.
bool ReadConfigText(const std::string& path, std::string* text, std::string* error);

// Merges text held in memory into `message` (fields it does not name are kept);
// `origin` names the text in the error.
bool MergeTextProto(const std::string& text, const std::string& origin,
                    google::protobuf::Message* message, std::string* error);

}  // namespace lsnav::common
