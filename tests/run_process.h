#pragma once

#include <string>

namespace lsnav::tests {

struct ProcessResult {
  int exit_code;    // -1 if the process did not exit normally
  std::string out;  // stdout and stderr together
};

// Runs a shell command to completion.
ProcessResult Execute(const std::string& command);

// Number of newline-terminated lines in `text`.
int CountLines(const std::string& text);

}  // namespace lsnav::tests
