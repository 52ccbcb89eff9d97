#pragma once

#include <chrono>
#include <memory>
#include <string>

namespace lsnav::cli::launch {

// A pipe a child reports on, a line per event (lsnav-learner --notify-fd): the launcher
// waits on it with poll() instead of reading the child's files in a loop. Not
// thread-safe.
class NotifyPipe {
 public:
  // nullptr and a one-line `error` if the pipe cannot be made.
  static std::unique_ptr<NotifyPipe> Create(std::string* error);
  ~NotifyPipe();
  // The end to hand to the child (ChildProcess::Spawn's inherit_fd).
  int write_fd() const { return write_fd_; }
  // Once the child has it: so that the child's exit reads as the end of the pipe.
  void CloseWriteEnd();
  // Waits up to `timeout` for a whole line (without its newline); a runaway line of more
  // than 256 characters is dropped. False on timeout or
  // once the pipe has ended (ended() then says so).
  bool NextLine(std::chrono::milliseconds timeout, std::string* line);
  bool ended() const { return ended_; }

 private:
  NotifyPipe(int read_fd, int write_fd) : read_fd_(read_fd), write_fd_(write_fd) {}
  int read_fd_;
  int write_fd_;
  bool ended_ = false;
  std::string buffer_;
};

}  // namespace lsnav::cli::launch
