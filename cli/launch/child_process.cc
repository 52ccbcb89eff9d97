#include "cli/launch/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

namespace lsnav::cli::launch {

double CpuSeconds(const rusage& usage) {
  return usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec + usage.ru_stime.tv_usec * 1e-6;
}

std::string SiblingBinary(const std::string& name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / name).string();
}

std::unique_ptr<ChildProcess> ChildProcess::Spawn(const std::string& name, const std::vector<std::string>& argv,
                                                  const std::string& log_path, std::string* error, int inherit_fd) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log = log_path.empty() ? -1 : ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (!log_path.empty() && log < 0) {
    *error = log_path + ": cannot open log file (" + std::strerror(errno) + ")";
    return nullptr;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    *error = name + ": fork failed (" + std::string(std::strerror(errno)) + ")";
    if (log >= 0) ::close(log);
    return nullptr;
  }
  if (pid == 0) {
    // A group of its own: a terminal's Ctrl-C reaches only the launcher, which forwards it
    // in the order that loses nothing (actors before the learner).
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    if (log >= 0) ::dup2(log, STDERR_FILENO);
    // dup2 clears close-on-exec on the copy; a descriptor that already is 3 keeps its flag.
    if (inherit_fd == 3) ::fcntl(3, F_SETFD, 0);
    if (inherit_fd >= 0 && inherit_fd != 3) ::dup2(inherit_fd, 3);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  if (log >= 0) ::close(log);
  return std::unique_ptr<ChildProcess>(new ChildProcess(name, pid));
}

ChildProcess::~ChildProcess() {
  if (Running()) {
    Signal(SIGKILL);
    WaitFor(5);
  }
}

void ChildProcess::Signal(int signal) const {
  if (!exited_) ::kill(pid_, signal);
}

bool ChildProcess::Running() {
  if (exited_) return false;
  int status = 0;
  rusage usage{};
  if (::wait4(pid_, &status, WNOHANG, &usage) != pid_) return true;
  exited_ = true;
  code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  cpu_seconds_ = CpuSeconds(usage);
  return false;
}

bool ChildProcess::WaitFor(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (Running()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::string ChildProcess::DescribeExit() const {
  if (!exited_) return "still running";
  if (code_ >= 0) return "exited with code " + std::to_string(code_);
  return std::string("killed by signal ") + std::to_string(-code_) + " (" + ::strsignal(-code_) + ")";
}

}  // namespace lsnav::cli::launch
