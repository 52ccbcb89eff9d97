#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lsnav::actors::env {

// A grid's per-cell yes/no rule, memoised and kept in a file between processes. The
// localisable shaping's rule costs ~0.5 s of simulated scans per map load, which every
// actor start paid before it could act; a restarted actor now reads it back in ~1 ms.
// The file carries its key (what the rule depends on), the build that wrote it (the
// commit; for a build with local changes, the executable's size and time as well, as no
// commit names its code) and its cell count: a file written for another key or build,
// or a truncated or damaged one, is ignored and rewritten, so a stale or broken cache
// can cost time but never change a value. Not thread-safe.
class CellRuleCache {
 public:
  // `path` empty: memoise in memory only.
  CellRuleCache(std::string path, std::string key, int num_cells);

  // The rule at cell `index`, from the file or from `compute`, which runs once per cell.
  bool Get(int index, const std::function<bool()>& compute);

  // Whether the file held this key's cells when constructed.
  bool loaded() const { return loaded_; }

  // Writes the file if a cell was computed: atomically, through a temporary of this
  // writer, so concurrent writers of the same cells never leave a torn file. False and a
  // one-line `error` on failure, which leaves the values in memory intact.
  bool Save(std::string* error) const;

 private:
  enum Cell : uint8_t { kUnknown = 0, kNo = 1, kYes = 2 };

  const std::string path_;
  const std::string header_;
  std::vector<uint8_t> cells_;
  bool loaded_ = false;
  bool computed_ = false;
};

// Where lsnav keeps caches: $LSNAV_CACHE_DIR, else $XDG_CACHE_HOME/lsnav, else
// $HOME/.cache/lsnav; empty (no disk cache) if none is set.
std::string CacheDirectory();

}  // namespace lsnav::actors::env
