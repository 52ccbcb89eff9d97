#include "common/peers/credit_ledger.h"

#include <algorithm>

namespace lsnav::common {

CreditLedger::Report CreditLedger::OnProgress(uint64_t session, uint64_t writer, uint64_t taken,
                                              Clock::time_point now) {
  // A count above what this session sent is a lie or another session's: cap it.
  taken = std::min(taken, sent_);
  const bool same = following_ && session == session_ && writer == writer_;
  if (same) {
    heard_ = now;
    taken_ = std::max(taken_, taken);
    return Report::kAccepted;
  }
  if (LearnerPresent(now)) return Report::kOtherLearner;
  following_ = true;
  session_ = session;
  writer_ = writer;
  heard_ = now;
  written_off_ = sent_;
  taken_at_switch_ = taken_ = taken;
  return Report::kSwitched;
}

}  // namespace lsnav::common
