#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// The flags every command that takes a config shares: --config FILE and repeated
// --set field.path=value.
class ConfigFlags {
 public:
  // `positional` also accepts the file as the command's first positional argument.
  void AddTo(CLI::App* app, bool positional = false);

  // Loads and validates the config the flags name; on failure sets `error`.
  bool Load(proto::ExperimentConfig* config, std::string* error) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_ = "configs/paper.textproto";
  std::vector<std::string> overrides_;
};

// Adds --log-level to `app`; the level is written to `level`.
void AddLogLevelFlag(CLI::App* app, std::string* level);

// Parses the command line. Returns -1 when the program should go on, otherwise the
// exit code: 0 after printing --help, non-zero after printing one line about a bad flag.
int ParseCommandLine(CLI::App* app, int argc, char** argv);

}  // namespace lsnav::common
