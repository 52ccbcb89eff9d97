#pragma once

#include <string>

namespace google::protobuf {
class Message;
}

namespace lsnav::common {

// Applies one "field.path=value" override to `message`. The value is written in text
// format ("5", "true", "POINT_TO_LINE", "[-1.5, 0, 1.5]", "{ ... }"); a bare string
// value needs no quotes. A repeated field is replaced, not appended to. On failure
// returns false and sets `error` to one line naming the override and the problem.
bool ApplyOverride(const std::string& assignment, google::protobuf::Message* message,
                   std::string* error);

}  // namespace lsnav::common
