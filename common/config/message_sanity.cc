#include "common/config/message_sanity.h"

#include <fmt/format.h>

#include <cmath>

namespace lsnav::common {
namespace {

namespace pb = google::protobuf;

void Walk(const pb::Message& message, const std::string& prefix, size_t max_string, std::vector<std::string>* out) {
  const pb::Reflection* reflection = message.GetReflection();
  std::vector<const pb::FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const pb::FieldDescriptor* f : fields) {
    const std::string name = prefix + f->name();
    const int count = f->is_repeated() ? reflection->FieldSize(message, f) : 1;
    for (int i = 0; i < count; ++i) {
      const std::string path = f->is_repeated() ? fmt::format("{}[{}]", name, i) : name;
      double number = 0;
      bool is_number = true;
      switch (f->cpp_type()) {
        case pb::FieldDescriptor::CPPTYPE_DOUBLE:
          number = f->is_repeated() ? reflection->GetRepeatedDouble(message, f, i) : reflection->GetDouble(message, f);
          break;
        case pb::FieldDescriptor::CPPTYPE_FLOAT:
          number = f->is_repeated() ? reflection->GetRepeatedFloat(message, f, i) : reflection->GetFloat(message, f);
          break;
        case pb::FieldDescriptor::CPPTYPE_STRING: {
          is_number = false;
          std::string scratch;
          const std::string& s = f->is_repeated() ? reflection->GetRepeatedStringReference(message, f, i, &scratch)
                                                  : reflection->GetStringReference(message, f, &scratch);
          if (s.size() > max_string) {
            out->push_back(fmt::format("{}: must be at most {} characters, got {}", path, max_string, s.size()));
          }
          break;
        }
        case pb::FieldDescriptor::CPPTYPE_ENUM: {
          // proto3 enums are open: the text format takes any number, and a switch on it
          // would fall to its default.
          is_number = false;
          const int value = f->is_repeated() ? reflection->GetRepeatedEnumValue(message, f, i)
                                             : reflection->GetEnumValue(message, f);
          if (f->enum_type()->FindValueByNumber(value) == nullptr) {
            std::string known;
            for (int k = 0; k < f->enum_type()->value_count(); ++k) {
              known += (k == 0 ? "" : ", ") + f->enum_type()->value(k)->name();
            }
            out->push_back(fmt::format("{}: must be one of {}, got {}", path, known, value));
          }
          break;
        }
        case pb::FieldDescriptor::CPPTYPE_MESSAGE:
          is_number = false;
          Walk(f->is_repeated() ? reflection->GetRepeatedMessage(message, f, i) : reflection->GetMessage(message, f),
               path + ".", max_string, out);
          break;
        default:
          is_number = false;
      }
      if (is_number && !std::isfinite(number)) out->push_back(fmt::format("{}: must be finite, got {}", path, number));
    }
  }
}

}  // namespace

std::vector<std::string> MalformedFields(const pb::Message& message, size_t max_string) {
  std::vector<std::string> out;
  Walk(message, "", max_string, &out);
  return out;
}

namespace {

constexpr size_t kShownChars = 64;

std::string Shown(const std::string& value) {
  std::string shown = value.substr(0, kShownChars);
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return shown;
}

}  // namespace

std::string QuotedValue(const std::string& value) {
  if (value.size() <= kShownChars) return "'" + Shown(value) + "'";
  return fmt::format("'{}...' ({} characters)", Shown(value), value.size());
}

std::string ShortValue(const std::string& value) {
  if (value.size() <= kShownChars) return Shown(value);
  return fmt::format("{}... ({} characters)", Shown(value), value.size());
}

std::string JoinProblems(const std::vector<std::string>& problems) {
  constexpr size_t kShown = 5;
  std::string line;
  for (size_t i = 0; i < problems.size() && i < kShown; ++i) line += (i == 0 ? "" : "; ") + problems[i];
  if (problems.size() > kShown) line += fmt::format("; and {} more", problems.size() - kShown);
  return line;
}

}  // namespace lsnav::common
