#include "common/config/text_proto_file.h"

#include <fstream>
#include <sstream>

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

namespace lsnav::common {
namespace {

// Keeps the first error with its position; protobuf reports 0-based lines and columns.
class FirstErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstErrorCollector(std::string origin) : origin_(std::move(origin)) {}

  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!error_.empty()) return;
    // The parser quotes the offending token, which may be megabytes long.
    constexpr size_t kMaxMessage = 200;
    error_ = origin_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " +
             (message.size() <= kMaxMessage ? message : message.substr(0, kMaxMessage) + "...");
    for (char& c : error_) {
      if (c == '\n' || c == '\r') c = ' ';
    }
  }

  const std::string& error() const { return error_; }

 private:
  std::string origin_;
  std::string error_;
};

}  // namespace

bool MergeTextProto(const std::string& text, const std::string& origin,
                    google::protobuf::Message* message, std::string* error) {
  FirstErrorCollector collector(origin);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  if (parser.MergeFromString(text, message)) return true;
  *error = collector.error().empty() ? origin + ": cannot parse" : collector.error();
  return false;
}

bool ReadConfigText(const std::string& path, std::string* text, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open file";
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  // A config or map is kilobytes; a file this big is not one, and reading it whole would
  // take its size in memory several times over.
  constexpr std::streamoff kMaxFileBytes = 16 << 20;
  if (size > kMaxFileBytes) {
    *error = path + ": " + std::to_string(size) + " bytes, more than a config or map may be (16 MiB)";
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  *text = buffer.str();
  return true;
}

bool ReadTextProtoFile(const std::string& path, google::protobuf::Message* message,
                       std::string* error) {
  std::string text;
  if (!ReadConfigText(path, &text, error)) return false;
  message->Clear();
  return MergeTextProto(text, path, message, error);
}

}  // namespace lsnav::common
