#pragma once

#include <google/protobuf/message.h>

#include <cstddef>
#include <string>
#include <vector>

namespace lsnav::common {

// Strings a config may hold (paths, host names, ids): longer is a mistake or an attack.
inline constexpr size_t kMaxConfigString = 1024;

// Every float or double anywhere in `message` that is NaN or infinite, every enum
// holding a number its type does not name, and every string longer than `max_string`
// characters, as "field.path: ..." (one per field). A rule like "must be > 0" does not
// catch +inf, and no rule at all looks at some fields.
std::vector<std::string> MalformedFields(const google::protobuf::Message& message, size_t max_string);

// 'value' for a message, cut to its first 64 characters (and its length said) and with
// control characters shown as '?', so that an error stays one short line.
std::string QuotedValue(const std::string& value);
// The same without the quotes: "value", or "value... (N characters)".
std::string ShortValue(const std::string& value);

// Problems as one line: the first five joined with "; ", then how many more.
std::string JoinProblems(const std::vector<std::string>& problems);

}  // namespace lsnav::common
