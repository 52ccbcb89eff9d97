#include "actors/env/cell_rule_cache.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>

#include "common/config/provenance.h"
#include "common/io/output_file.h"

namespace lsnav::actors::env {
namespace {

constexpr char kFormat[] = "lsnav cell rule cache 1";

std::string BuildIdentity() {
  const std::string commit = common::BuildCommit();
  if (commit.size() == 40) return commit;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  const auto size = std::filesystem::file_size(exe, error);
  const auto time = std::filesystem::last_write_time(exe, error).time_since_epoch().count();
  // Unreadable: this process's own identity, so that no other build's file matches.
  if (error) return commit + " pid " + std::to_string(::getpid());
  return commit + " " + exe.string() + " " + std::to_string(size) + " " + std::to_string(time);
}

}  // namespace

CellRuleCache::CellRuleCache(std::string path, std::string key, int num_cells)
    : path_(std::move(path)),
      header_(std::string(kFormat) + "\n" + key + "\n" + BuildIdentity() + "\n" + std::to_string(num_cells) + "\n"),
      cells_(num_cells, kUnknown) {
  if (path_.empty()) return;
  std::ifstream in(path_, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (content.size() != header_.size() + cells_.size() || content.compare(0, header_.size(), header_) != 0) return;
  for (size_t i = 0; i < cells_.size(); ++i) {
    const auto cell = static_cast<uint8_t>(content[header_.size() + i]);
    if (cell > kYes) {  // damaged: start afresh rather than trust any of it
      std::fill(cells_.begin(), cells_.end(), kUnknown);
      return;
    }
    cells_[i] = cell;
  }
  loaded_ = true;
}

bool CellRuleCache::Get(int index, const std::function<bool()>& compute) {
  uint8_t& cell = cells_.at(index);
  if (cell == kUnknown) {
    cell = compute() ? kYes : kNo;
    computed_ = true;
  }
  return cell == kYes;
}

bool CellRuleCache::Save(std::string* error) const {
  if (path_.empty() || !computed_) return true;
  const std::string content = header_ + std::string(cells_.begin(), cells_.end());
  return common::WriteFileAtomically(path_, content, error, common::UniqueTemporaryPathFor(path_));
}

std::string CacheDirectory() {
  const auto set = [](const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : std::string();
  };
  if (!set("LSNAV_CACHE_DIR").empty()) return set("LSNAV_CACHE_DIR");
  if (!set("XDG_CACHE_HOME").empty()) return set("XDG_CACHE_HOME") + "/lsnav";
  if (!set("HOME").empty()) return set("HOME") + "/.cache/lsnav";
  return "";
}

}  // namespace lsnav::actors::env
