#pragma once

#include <string>

namespace lsnav::common {

// Where to write a file that CommitFile will then put at `path`.
std::string TemporaryPathFor(const std::string& path);

// Makes the completely written `temporary` the file at `path`: fsync, then rename, so
// neither a reader nor a crash ever sees a truncated file (or one whose data is still in
// flight). On failure removes `temporary` and returns false with a one-line error.
bool CommitFile(const std::string& temporary, const std::string& path, std::string* error);

// A temporary for `path` that no other writer uses, when several processes (containers,
// whose pids repeat, among them) may write the same file at once.
std::string UniqueTemporaryPathFor(const std::string& path);

// Writes `content` to `path` through `temporary` (TemporaryPathFor if empty) and CommitFile.
bool WriteFileAtomically(const std::string& path, const std::string& content, std::string* error,
                         const std::string& temporary = "");

}  // namespace lsnav::common
