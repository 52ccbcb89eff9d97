#include "common/io/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>

#include <fmt/format.h>

namespace lsnav::common {

std::string TemporaryPathFor(const std::string& path) { return path + ".tmp"; }

bool CommitFile(const std::string& temporary, const std::string& path, std::string* error) {
  const int fd = ::open(temporary.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int sync_errno = errno;
  if (fd >= 0) ::close(fd);
  if (!synced || std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int cause = synced ? errno : sync_errno;
    std::remove(temporary.c_str());
    *error = path + ": cannot write file (" + std::strerror(cause) + ")";
    return false;
  }
  return true;
}

std::string UniqueTemporaryPathFor(const std::string& path) {
  std::random_device random;
  const uint64_t nonce = (uint64_t{random()} << 32) | random();
  return fmt::format("{}.tmp.{:016x}", path, nonce);
}

bool WriteFileAtomically(const std::string& path, const std::string& content, std::string* error,
                         const std::string& temporary_path) {
  const std::string temporary = temporary_path.empty() ? TemporaryPathFor(path) : temporary_path;
  std::ofstream out(temporary, std::ios::binary);
  out << content;
  out.close();
  if (!out) {
    std::remove(temporary.c_str());
    *error = path + ": cannot write file";
    return false;
  }
  return CommitFile(temporary, path, error);
}

}  // namespace lsnav::common
