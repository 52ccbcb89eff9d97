#include "common/config/config_override.h"

#include "common/config/message_sanity.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include "common/config/text_proto_file.h"
#include "google/protobuf/stubs/strutil.h"

namespace lsnav::common {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

std::string Quoted(const std::string& value) {
  if (!value.empty() && (value.front() == '"' || value.front() == '\'')) return value;
  return "\"" + google::protobuf::CEscape(value) + "\"";
}

}  // namespace

bool ApplyOverride(const std::string& assignment, Message* message, std::string* error) {
  const std::string where = "--set " + ShortValue(assignment);
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    *error = where + ": expected field.path=value";
    return false;
  }
  const std::string path = assignment.substr(0, equals);
  const std::string value = assignment.substr(equals + 1);

  Message* parent = message;
  std::string walked;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string name = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const FieldDescriptor* field = parent->GetDescriptor()->FindFieldByName(name);
    walked += (walked.empty() ? "" : ".") + name;
    if (field == nullptr) {
      *error = where + ": " + walked + ": no such field in " +
               parent->GetDescriptor()->full_name();
      return false;
    }
    if (dot == std::string::npos) {
      // Clearing first makes a repeated override replace the list instead of appending.
      parent->GetReflection()->ClearField(parent, field);
      // A bare string is quoted for the user; a list or an already quoted string is text format.
      const bool bare_string = field->cpp_type() == FieldDescriptor::CPPTYPE_STRING &&
                               (value.empty() || (value.front() != '[' && value.front() != '"'));
      const std::string text = name + ": " + (bare_string ? Quoted(value) : value);
      std::string parse_error;
      if (!MergeTextProto(text, "value", parent, &parse_error)) {
        *error = where + ": bad value " + QuotedValue(value) + " for " + walked + " (" +
                 parse_error.substr(parse_error.find(' ') + 1) + ")";
        return false;
      }
      return true;
    }
    if (field->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE || field->is_repeated()) {
      *error = where + ": " + walked + " is not a message, cannot descend into it";
      return false;
    }
    parent = parent->GetReflection()->MutableMessage(parent, field);
    start = dot + 1;
  }
}

}  // namespace lsnav::common
