#include "actors/env/health_calibration.h"

#include "common/math/statistics.h"

namespace lsnav::actors::env {
namespace {

const double kPositiveGrowth = slam::DriftLabelOptions().positive_growth_m;
constexpr int kThresholdGrid = 300;
constexpr double kMinUnsafeVisit = 3.0;  // metres inside an UNSAFE region to count as going down it

proto::DetectionSummary Summary(const HealthDataset& dataset, double threshold, const slam::DetectionCounts& c) {
  proto::DetectionSummary s;
  s.set_threshold(threshold);
  s.set_false_alarms_per_100m(c.FalseAlarmsPer100m());
  s.set_false_alarms(c.false_alarms);
  s.set_caught_in_time(c.CaughtFraction());
  s.set_stretches(c.stretches);
  s.set_caught(c.caught_in_time);
  s.set_median_delay_m(c.MedianDelay());
  s.set_events(c.events);
  s.set_events_caught_in_time(c.EventsCaughtFraction());
  s.set_onsets(c.onsets);
  s.set_justified_onset_fraction(c.onsets > 0 ? static_cast<double>(c.justified_onsets) / c.onsets : 0.0);
  s.set_peak_justified_onset_fraction(c.onsets > 0 ? static_cast<double>(c.peak_justified_onsets) / c.onsets
                                                   : 0.0);
  s.set_episodes_with_peak_unjustified_onset(
      dataset.trajectories > 0
          ? static_cast<double>(c.trajectories_with_peak_unjustified_onset) / dataset.trajectories
          : 0.0);
  s.set_flagged_travel_fraction(c.travel_m > 0 ? c.flagged_travel_m / c.travel_m : 0.0);
  s.set_episodes_with_unjustified_onset(
      dataset.trajectories > 0 ? static_cast<double>(c.trajectories_with_unjustified_onset) / dataset.trajectories
                               : 0.0);
  return s;
}

// Visits to UNSAFE regions, each judged once it ends: those with kMinUnsafeVisit of
// travel inside, and those with a degrading scan, and how many of each were flagged.
void JudgeUnsafeVisits(const HealthDataset& dataset, double threshold, proto::CalibrationReport* r) {
  int entries = 0, entries_flagged = 0, degrading = 0, degrading_flagged = 0;
  size_t begin = 0;
  bool visit_flagged = false, visit_degrading = false;
  for (size_t i = 0; i <= dataset.scans.size(); ++i) {
    const bool inside = i < dataset.scans.size() && dataset.in_unsafe[i];
    const bool continues = inside && i > 0 && dataset.in_unsafe[i - 1] &&
                           dataset.scans[i - 1].trajectory == dataset.scans[i].trajectory;
    if (!continues && i > 0 && dataset.in_unsafe[i - 1]) {
      if (dataset.scans[i - 1].travel_m - dataset.scans[begin].travel_m >= kMinUnsafeVisit) {
        ++entries;
        entries_flagged += visit_flagged;
      }
      degrading += visit_degrading;
      degrading_flagged += visit_degrading && visit_flagged;
    }
    if (!inside) continue;
    if (!continues) begin = i, visit_flagged = false, visit_degrading = false;
    visit_flagged = visit_flagged || dataset.configured_scores[i] >= threshold;
    visit_degrading = visit_degrading || dataset.scans[i].label == slam::DriftLabel::kPositive;
  }
  r->set_unsafe_entries(entries);
  r->set_unsafe_entries_flagged(entries_flagged);
  r->set_degrading_unsafe_entries(degrading);
  r->set_degrading_unsafe_entries_flagged(degrading_flagged);
}

}  // namespace

proto::DetectionSummary SummariseDetection(const HealthDataset& dataset, const std::vector<double>& scores,
                                           double threshold) {
  return Summary(dataset, threshold,
                 slam::CountDetections(dataset.scans, slam::Flags(scores, threshold), kPositiveGrowth));
}

proto::CalibrationReport CalibrateHealth(const HealthDataset& dataset, const std::vector<HealthCandidate>& candidates,
                                         const proto::LostDetectorOptions& configured,
                                         double target_false_alarms_per_100m) {
  proto::CalibrationReport r;
  r.set_trajectories(dataset.trajectories);
  r.set_scans(static_cast<int>(dataset.scans.size()));
  r.set_target_false_alarms_per_100m(target_false_alarms_per_100m);
  int positive = 0, negative = 0, positive_inside = 0, negative_inside = 0, inside = 0, inside_positive = 0;
  for (size_t i = 0; i < dataset.scans.size(); ++i) {
    const slam::LabelledScan& s = dataset.scans[i];
    const bool is_positive = s.label == slam::DriftLabel::kPositive;
    const bool is_negative = s.label == slam::DriftLabel::kNegative;
    positive += is_positive;
    negative += is_negative;
    if (dataset.in_unsafe[i]) {
      ++inside;
      inside_positive += is_positive;
      positive_inside += is_positive;
      negative_inside += is_negative;
    }
  }
  const slam::DetectionCounts travel =
      slam::CountDetections(dataset.scans, std::vector<bool>(dataset.scans.size(), false), kPositiveGrowth);
  r.set_travel_m(travel.travel_m);
  r.set_negative_travel_m(travel.negative_travel_m);
  r.set_positive_scans(positive);
  r.set_negative_scans(negative);
  r.set_unlabelled_scans(static_cast<int>(dataset.scans.size()) - positive - negative);
  r.set_positive_inside_unsafe(positive > 0 ? static_cast<double>(positive_inside) / positive : 0.0);
  r.set_negative_inside_unsafe(negative > 0 ? static_cast<double>(negative_inside) / negative : 0.0);
  r.set_unsafe_scans_positive(inside > 0 ? static_cast<double>(inside_positive) / inside : 0.0);

  auto judge = [&](const std::vector<double>& scores, proto::CandidateReport* c) {
    std::vector<double> pos, neg;
    for (size_t i = 0; i < dataset.scans.size(); ++i) {
      if (dataset.scans[i].label == slam::DriftLabel::kPositive) pos.push_back(scores[i]);
      if (dataset.scans[i].label == slam::DriftLabel::kNegative) neg.push_back(scores[i]);
    }
    c->set_signal_median_positive(common::Median(pos));
    c->set_signal_median_negative(common::Median(neg));
    c->set_roc_auc(slam::RocAuc(std::move(pos), std::move(neg)));
    const slam::ThresholdChoice choice = slam::ChooseThreshold(dataset.scans, scores, target_false_alarms_per_100m,
                                                               kPositiveGrowth, kThresholdGrid);
    *c->mutable_at_target() = Summary(dataset, choice.threshold, choice.counts);
  };
  for (size_t k = 0; k < candidates.size(); ++k) {
    proto::CandidateReport* c = r.add_candidates();
    c->set_name(candidates[k].name);
    c->set_signal(proto::HealthSignal_Name(candidates[k].detector.signal()));
    c->set_covariance_model(proto::CovarianceModel_Name(candidates[k].covariance_model));
    c->set_persistence_k(candidates[k].detector.persistence_k());
    c->set_persistence_n(candidates[k].detector.persistence_n());
    judge(dataset.candidate_scores[k], c);
  }
  proto::CandidateReport configured_at_target;
  judge(dataset.configured_scores, &configured_at_target);
  r.set_suggested_threshold(configured_at_target.at_target().threshold());
  r.set_configured_signal(proto::HealthSignal_Name(configured.signal()));
  *r.mutable_configured() = SummariseDetection(dataset, dataset.configured_scores, configured.threshold());
  JudgeUnsafeVisits(dataset, configured.threshold(), &r);
  return r;
}

}  // namespace lsnav::actors::env
