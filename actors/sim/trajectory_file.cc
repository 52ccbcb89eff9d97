#include "actors/sim/trajectory_file.h"

#include <google/protobuf/util/json_util.h>

#include "common/config/message_sanity.h"

namespace lsnav::actors::sim {

bool ReadTrajectories(const std::string& path, std::vector<proto::Trajectory>* trajectories,
                      std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open file";
    return false;
  }
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    proto::Trajectory trajectory;
    const auto status = google::protobuf::util::JsonStringToMessage(line, &trajectory);
    if (!status.ok()) {
      // The parser's message quotes the line and points under it: keep its first line.
      const std::string message(status.message());
      *error = path + ":" + std::to_string(line_number) + ": " + common::ShortValue(message.substr(0, message.find('\n')));
      return false;
    }
    trajectories->push_back(std::move(trajectory));
  }
  return true;
}

TrajectoryWriter::TrajectoryWriter(const std::string& path) : out_(path, std::ios::app) {}

void TrajectoryWriter::Append(const proto::Trajectory& trajectory) {
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(trajectory, &json, options);
  out_ << json << '\n';
  out_.flush();
}

}  // namespace lsnav::actors::sim
