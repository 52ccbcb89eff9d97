#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

struct rusage;

namespace lsnav::cli::launch {

// User + system seconds of a getrusage()/wait4() report.
double CpuSeconds(const rusage& usage);

// The lsnav-learner or lsnav-actor built beside this executable.
std::string SiblingBinary(const std::string& name);

// A child process of the launcher: spawned with fork/exec, signalled, reaped with its
// CPU time. Not thread-safe.
class ChildProcess {
 public:
  // Runs argv[0] with `argv`. Its stderr goes to `log_path` (appended) unless that is
  // empty; its stdout to /dev/null, as everything it reports is written to files.
  // `inherit_fd`, if not -1, is handed to it as descriptor 3 (a pipe it reports on).
  static std::unique_ptr<ChildProcess> Spawn(const std::string& name, const std::vector<std::string>& argv,
                                             const std::string& log_path, std::string* error, int inherit_fd = -1);
  ~ChildProcess();  // kills a child still running
  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  void Signal(int signal) const;
  // Reaps the child if it has exited; true while it runs.
  bool Running();
  // Waits up to `seconds` for the exit; true if it exited.
  bool WaitFor(double seconds);
  // "exited with code 0", "killed by signal 9" (only once it has exited).
  std::string DescribeExit() const;
  bool exited_cleanly() const { return exited_ && code_ == 0; }
  // User + system CPU seconds (once it has exited).
  double cpu_seconds() const { return cpu_seconds_; }

 private:
  ChildProcess(std::string name, pid_t pid) : name_(std::move(name)), pid_(pid) {}
  std::string name_;
  pid_t pid_;
  bool exited_ = false;
  int code_ = 0;    // exit code, or -signal
  double cpu_seconds_ = 0;
};

}  // namespace lsnav::cli::launch
