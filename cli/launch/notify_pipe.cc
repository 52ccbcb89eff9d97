#include "cli/launch/notify_pipe.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace lsnav::cli::launch {
namespace {

constexpr size_t kMaxLine = 256;

}  // namespace

std::unique_ptr<NotifyPipe> NotifyPipe::Create(std::string* error) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    *error = std::string("cannot make a pipe for the learner's state (") + std::strerror(errno) + ")";
    return nullptr;
  }
  return std::unique_ptr<NotifyPipe>(new NotifyPipe(fds[0], fds[1]));
}

NotifyPipe::~NotifyPipe() {
  CloseWriteEnd();
  ::close(read_fd_);
}

void NotifyPipe::CloseWriteEnd() {
  if (write_fd_ >= 0) ::close(write_fd_);
  write_fd_ = -1;
}

bool NotifyPipe::NextLine(std::chrono::milliseconds timeout, std::string* line) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      *line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return true;
    }
    if (ended_) return false;
    // Rounded up: poll() counts whole milliseconds, and a timeout must not end early.
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{read_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<int64_t>(0, left.count())));
    if (ready < 0 && errno == EINTR) continue;  // a signal; the caller looks at it
    if (ready <= 0) return false;
    char chunk[256];
    const ssize_t n = ::read(read_fd_, chunk, sizeof(chunk));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ended_ = true;
      continue;
    }
    buffer_.append(chunk, static_cast<size_t>(n));
    // A line longer than any state name is not one: dropped, so the buffer stays bounded.
    if (buffer_.find('\n') == std::string::npos && buffer_.size() > kMaxLine) buffer_.clear();
  }
}

}  // namespace lsnav::cli::launch
