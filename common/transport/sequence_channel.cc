#include "common/transport/sequence_channel.h"

#include <condition_variable>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/peers/credit_ledger.h"
#include "common/peers/session_tracker.h"
#include "common/transport/dds_entities.h"
#include "common/transport/sample_fields.h"
#include "common/transport/sample_limits.h"
#include "common/transport/schema_version.h"
#include "lsnav/dds/ingest_progressPubSubTypes.h"
#include "lsnav/dds/sample_limits.h"
#include "lsnav/dds/sequencePubSubTypes.h"

namespace lsnav::common {
namespace dds = eprosima::fastdds::dds;

namespace {

static_assert(kMaxSequenceSteps == lsnav::dds::MAX_SEQUENCE_STEPS && kMaxLstmUnits == lsnav::dds::MAX_LSTM_UNITS &&
                  kMaxObservationFloats == lsnav::dds::MAX_OBSERVATION_FLOATS &&
                  kMaxWeights == lsnav::dds::MAX_WEIGHTS && kMaxActorSessions == lsnav::dds::MAX_ACTOR_SESSIONS,
              "common/transport/sample_limits.h and idl/sample_limits.idl disagree");

using Clock = std::chrono::steady_clock;
constexpr char kTopic[] = "lsnav_sequences";
constexpr char kProgressTopic[] = "lsnav_ingest_progress";
// Credit keeps the learner's reader far below this (actors x max_in_flight); it is only
// the bound Fast DDS needs for a KEEP_ALL history, and with payloads preallocated at the
// type's maximum size (about 240 KB) the bound on the reader's memory too.
constexpr int kReaderCapacity = 4096;
// The learner reports progress at most this often while taking, and at least this often idle.
constexpr auto kProgressMinPeriod = std::chrono::milliseconds(20);
constexpr auto kProgressHeartbeat = std::chrono::milliseconds(250);
constexpr auto kLearnerSilence = std::chrono::seconds(2);
// Sessions the learner remembers (numbers, counts), and how long one silent session
// stays in the progress report: an actor paused longer gets its credit again once it
// sends (it still holds the last report's).
constexpr size_t kMaxSessions = kMaxActorSessions;
constexpr auto kReportedSilence = std::chrono::seconds(60);
// A session's numbers rise by one per sequence; a gap is only the samples rejected in
// between, so a bigger jump is not an honest actor's.
constexpr uint64_t kMaxSequenceJump = 1 << 16;

using SequenceType = lsnav::dds::SequenceSamplePubSubType;
using ProgressType = lsnav::dds::IngestProgressPubSubType;

// Progress is a running count, so only the newest matters: KEEP_LAST 1, reliable.
template <typename Qos>
void NewestProgress(Qos* qos) {
  qos->reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos->history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos->history().depth = 1;
}

}  // namespace

struct SequencePublisher::Impl : public dds::DataReaderListener, public dds::DataWriterListener {
  // Which participants' readers the sequence writer reaches: credit is only worth using
  // once the followed learner's own reader is among them (any other peer's reader, a
  // silent one say, reaches nobody who reports progress).
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) override {
    const uint64_t participant = ParticipantId(status.last_subscription_handle);
    std::lock_guard<std::mutex> lock(mutex);
    if (status.current_count_change > 0) {
      ++readers_of[participant];
    } else if (status.current_count_change < 0 && --readers_of[participant] <= 0) {
      readers_of.erase(participant);
    }
    changed.notify_all();
  }

  bool LearnerReaderMatched() const { return readers_of.count(learner_participant) > 0; }  // under mutex

  // Picks this session's count out of the learner's report.
  void on_data_available(dds::DataReader* reader) override {
    lsnav::dds::IngestProgress p;
    dds::SampleInfo info;
    while (reader->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (p.experiment_id() != experiment_id || p.schema_version() != kSchemaVersion) continue;  // another run
      if (p.actor_sessions().size() != p.taken().size()) {
        rejections.Reject("shape", "learner session " + std::to_string(p.learner_session()));
        continue;
      }
      uint64_t taken = 0;
      for (size_t i = 0; i < p.actor_sessions().size(); ++i) {
        if (p.actor_sessions()[i] == session) taken = std::max(taken, p.taken()[i]);
      }
      std::lock_guard<std::mutex> lock(mutex);
      const uint64_t before = ledger.learner_session();
      switch (ledger.OnProgress(p.learner_session(), WriterId(info), taken, Clock::now())) {
        case CreditLedger::Report::kAccepted:
          learner_participant = ParticipantId(info);
          break;
        case CreditLedger::Report::kSwitched:
          learner_participant = ParticipantId(info);
          spdlog::info("sequences: following learner session {:016x}{}", p.learner_session(),
                       before == 0 ? "" : fmt::format(" (was {:016x}, silent)", before));
          break;
        case CreditLedger::Report::kOtherLearner:
          rejections.Reject("other_learner", "learner session " + std::to_string(p.learner_session()));
          break;
      }
      changed.notify_all();
    }
  }

  dds::DataWriter* writer = nullptr;
  dds::DataReader* progress = nullptr;
  std::string experiment_id;
  SequenceShape shape;
  uint32_t actor_id = 0;
  uint64_t session = 0;
  Rejections rejections{"ingest_progress"};
  mutable std::mutex mutex;  // guards the ledger and the matching below
  mutable std::condition_variable changed;  // credit or matching may have changed
  CreditLedger ledger;
  uint64_t learner_participant = 0;             // the followed learner's
  std::map<uint64_t, int> readers_of;           // matched sequence readers by participant

  explicit Impl(int max_in_flight) : ledger(max_in_flight, kLearnerSilence) {}
};

SequencePublisher::SequencePublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SequencePublisher::~SequencePublisher() {
  if (impl_ && impl_->progress) impl_->progress->set_listener(nullptr);
  if (impl_ && impl_->writer) impl_->writer->set_listener(nullptr);
}

std::unique_ptr<SequencePublisher> SequencePublisher::Create(DdsParticipant* participant, const SequenceShape& shape,
                                                             uint32_t actor_id, int max_in_flight,
                                                             std::string* error) {
  auto& e = participant->entities();
  auto impl = std::make_unique<Impl>(max_in_flight);
  impl->experiment_id = participant->experiment_id();
  impl->shape = shape;
  impl->actor_id = actor_id;
  impl->session = participant->session();
  // Credit bounds what the learner has not acknowledged to max_in_flight, so a history
  // twice that never drops anything the learner still needs. KEEP_LAST, not KEEP_ALL: a
  // matched reader that never acknowledges (a stalled or hostile peer) would otherwise
  // fill the history and block every write (measured: 12 s frozen).
  impl->writer = CreateWriter<SequenceType>(
      e, kTopic, [max_in_flight](dds::DataWriterQos* qos) { ReliableKeepLast(qos, 2 * std::max(max_in_flight, 1)); },
      impl.get());
  impl->progress = CreateReader<ProgressType>(e, kProgressTopic, NewestProgress<dds::DataReaderQos>, impl.get());
  if (impl->writer == nullptr || impl->progress == nullptr) {
    *error = "transport: cannot create the sequence writer";
    return nullptr;
  }
  return std::unique_ptr<SequencePublisher>(new SequencePublisher(std::move(impl)));
}

bool SequencePublisher::HasCredit() const {
  // Progress can arrive before this writer has matched the learner's reader (endpoints
  // match one by one); a sequence written then would not reach the learner and its credit
  // never come back (measured: a stalled actor in 3 runs of 8).
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->LearnerReaderMatched() && impl_->ledger.HasCredit();
}

bool SequencePublisher::WaitForCredit(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->changed.wait_for(lock, timeout,
                                 [this] { return impl_->LearnerReaderMatched() && impl_->ledger.HasCredit(); });
}

uint64_t SequencePublisher::taken() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->ledger.settled();
}

bool SequencePublisher::LearnerPresent() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->LearnerReaderMatched() && impl_->ledger.LearnerPresent(Clock::now());
}

const Rejections& SequencePublisher::rejections() const { return impl_->rejections; }

bool SequencePublisher::Publish(const Sequence& s) {
  lsnav::dds::SequenceSample sample;
  sample.experiment_id(impl_->experiment_id);
  sample.schema_version(kSchemaVersion);
  sample.layout_hash(impl_->shape.layout_hash);
  sample.actor_id(impl_->actor_id);
  sample.session(impl_->session);
  sample.sequence_number(next_number_);
  FillSequenceBody(s, &sample);
  if (!impl_->writer->write(&sample)) return false;
  ++next_number_;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->ledger.OnSent();
  return true;
}

bool SequencePublisher::Flush(std::chrono::milliseconds timeout) {
  const double seconds = std::chrono::duration<double>(timeout).count();
  return impl_->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
         ReturnCode_t::RETCODE_OK;
}

int SequencePublisher::matched() const {
  dds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

struct SequenceSubscriber::Impl {
  // Converts `s` into `out` if it may be trusted; false (and counted) if not.
  bool Accept(lsnav::dds::SequenceSample& s, uint64_t writer, uint64_t participant, Sequence* out) {
    auto reject = [&](const char* reason) {
      // Named only on rejection: this runs for every sample.
      rejections.Reject(reason, "actor " + std::to_string(s.actor_id()) + " #" + std::to_string(s.sequence_number()));
      return false;
    };
    if (s.experiment_id() != experiment_id) return reject("experiment_id");
    if (s.schema_version() != kSchemaVersion) return reject("schema_version");
    if (s.layout_hash() != shape.layout_hash) return reject("layout_hash");
    Convert(s, out);
    if (const char* reason = SequenceRejection(*out, shape)) return reject(reason);
    std::lock_guard<std::mutex> lock(mutex);
    if (const char* reason = sessions.Check(s.actor_id(), s.session(), writer, participant, s.sequence_number())) {
      return reject(reason);
    }
    ++received[s.actor_id()];
    return true;
  }

  static void Convert(lsnav::dds::SequenceSample& s, Sequence* out) {
    out->length = static_cast<int>(s.length());
    out->observation_size = static_cast<int>(s.observation_size());
    out->observations = std::move(s.observations());
    out->actions.assign(s.actions().begin(), s.actions().end());
    out->rewards = std::move(s.rewards());
    out->discounts = std::move(s.discounts());
    out->valid = std::move(s.valid());
    out->initial_h = std::move(s.initial_h());
    out->initial_c = std::move(s.initial_c());
    out->actor_id = s.actor_id();
    out->policy_version = s.policy_version();
    out->priority = s.priority();
    out->starts_episode = s.starts_episode();
  }

  // Tells the actors what has been taken, at most every kProgressMinPeriod, and every
  // kProgressHeartbeat even when idle, so they know a learner is there.
  void ReportProgress(bool changed) {
    const auto now = Clock::now();
    const auto since = now - reported;
    if (!(changed && since >= kProgressMinPeriod) && since < kProgressHeartbeat) return;
    lsnav::dds::IngestProgress p;
    p.experiment_id(experiment_id);
    p.schema_version(kSchemaVersion);
    p.learner_session(learner_session);
    for (const auto& [session, count] : taken) {
      if (now - count.heard > kReportedSilence) continue;
      p.actor_sessions().push_back(session);
      p.taken().push_back(count.taken);
    }
    progress->write(&p);
    reported = now;
    unreported = false;
  }

  dds::DataReader* reader = nullptr;
  dds::DataWriter* progress = nullptr;
  std::string experiment_id;
  uint64_t learner_session = 0;
  SequenceShape shape;
  Rejections rejections{"sequences"};
  mutable std::mutex mutex;
  SessionTracker sessions{kMaxSequenceJump, kMaxSessions};
  std::map<uint32_t, int64_t> received;
  struct Taken {
    uint64_t taken = 0;  // samples of the session taken, valid or not
    Clock::time_point heard;
  };
  std::map<uint64_t, Taken> taken;  // by actor session

  // Counts a sample of `session` taken; the least recently heard session is forgotten
  // past kMaxSessions, so invented sessions cannot grow the map (or the report).
  void CountTaken(uint64_t session) {
    if (taken.size() >= kMaxSessions && taken.count(session) == 0) {
      taken.erase(std::min_element(taken.begin(), taken.end(), [](const auto& a, const auto& b) {
        return a.second.heard < b.second.heard;
      }));
    }
    Taken& t = taken[session];
    ++t.taken;
    t.heard = Clock::now();
  }
  Clock::time_point reported;
  bool unreported = false;
};

SequenceSubscriber::SequenceSubscriber(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SequenceSubscriber::~SequenceSubscriber() = default;  // the participant deletes its entities

std::unique_ptr<SequenceSubscriber> SequenceSubscriber::Create(DdsParticipant* participant,
                                                               const SequenceShape& shape, std::string* error) {
  auto& e = participant->entities();
  auto impl = std::make_unique<Impl>();
  impl->experiment_id = participant->experiment_id();
  impl->learner_session = participant->session();
  impl->shape = shape;
  impl->reader = CreateReader<SequenceType>(e, kTopic, [](dds::DataReaderQos* qos) { ReliableKeepAll(qos, kReaderCapacity); });
  impl->progress = CreateWriter<ProgressType>(e, kProgressTopic, NewestProgress<dds::DataWriterQos>);
  if (impl->reader == nullptr || impl->progress == nullptr) {
    *error = "transport: cannot create the sequence reader";
    return nullptr;
  }
  return std::unique_ptr<SequenceSubscriber>(new SequenceSubscriber(std::move(impl)));
}

bool SequenceSubscriber::Take(std::chrono::milliseconds timeout, Sequence* sequence) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  lsnav::dds::SequenceSample s;
  dds::SampleInfo info;
  while (true) {
    while (impl_->reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      impl_->CountTaken(s.session());  // rejected samples free their credit too
      impl_->unreported = true;
      const bool valid = impl_->Accept(s, WriterId(info), ParticipantId(info), sequence);
      impl_->ReportProgress(true);
      if (valid) return true;
    }
    impl_->ReportProgress(impl_->unreported);
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return false;
    const auto wait = std::min<Clock::duration>(left, kProgressHeartbeat);
    impl_->reader->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(std::chrono::duration<double>(wait).count()));
  }
}

void SequenceSubscriber::KeepAlive() { impl_->ReportProgress(impl_->unreported); }

const Rejections& SequenceSubscriber::rejections() const { return impl_->rejections; }

bool SequenceSubscriber::Vouches(uint32_t actor_id, uint64_t session, uint64_t participant) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->sessions.Vouches(actor_id, session, participant);
}

std::map<uint32_t, int64_t> SequenceSubscriber::received() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->received;
}

std::map<std::pair<uint32_t, uint64_t>, int64_t> SequenceSubscriber::received_by_session() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->sessions.Taken();
}

}  // namespace lsnav::common
