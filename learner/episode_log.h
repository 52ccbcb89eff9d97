#pragma once

#include <google/protobuf/util/json_util.h>

#include <istream>
#include <string>

#include "lsnav/proto/episode.pb.h"

namespace lsnav::learner {

// Calls `visit` with each record of an episode log (episodes.jsonl: one JSON record per
// line), skipping a line cut by a kill.
template <typename Visit>
void ForEachEpisodeRecord(std::istream& log, Visit visit) {
  for (std::string line; std::getline(log, line);) {
    proto::EpisodeRecord record;
    if (google::protobuf::util::JsonStringToMessage(line, &record).ok()) visit(record);
  }
}

}  // namespace lsnav::learner
