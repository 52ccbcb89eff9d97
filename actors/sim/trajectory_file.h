#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors::sim {

// Trajectory files hold one lsnav.proto.Trajectory per line in protobuf JSON, so they
// can be appended to while a run goes on and read line by line by any tool.
bool ReadTrajectories(const std::string& path, std::vector<proto::Trajectory>* trajectories,
                      std::string* error);

// Appends trajectories to a file, one flushed line each.
class TrajectoryWriter {
 public:
  explicit TrajectoryWriter(const std::string& path);
  bool ok() const { return static_cast<bool>(out_); }
  void Append(const proto::Trajectory& trajectory);

 private:
  std::ofstream out_;
};

}  // namespace lsnav::actors::sim
