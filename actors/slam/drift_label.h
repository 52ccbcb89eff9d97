#pragma once

#include <vector>

namespace lsnav::actors::slam {

// The ground truth for localisation failure that nobody draws by hand: what the true
// error does over the next stretch of travel, which only a simulator can see.
enum class DriftLabel {
  kUnlabelled = 0,
  // The true error grows by at least positive_growth_m over the next horizon_m of travel.
  kPositive = 1,
  // It never grows by negative_growth_m or more within that horizon.
  kNegative = 2,
};

struct DriftLabelOptions {
  /// metres of true travel looked ahead
  double horizon_m = 1.5;
  /// metres of error growth that make a scan positive
  double positive_growth_m = 0.05;
  /// metres of error growth a negative scan stays below
  double negative_growth_m = 0.01;
  // The peak reading: positive if the error is positive_growth_m higher anywhere within
  // the horizon, not only at its end. Where the estimate jitters by centimetres from scan
  // to scan (a degenerate corridor), the end-point reading is a coin toss even when the
  // error rises by decimetres on the way; the acceptance label is the end-point one.
  bool peak = false;
};

// Labels the scans of one trajectory from each scan's cumulative true travel (metres,
// non-decreasing) and true position error (metres). Scan i's horizon ends at the first
// scan j whose travel is at least travel[i] + horizon_m:
// - positive if error[j] - error[i] >= positive_growth_m (with `peak`: if any scan in
//   (i, j] is that much higher);
// - negative if no scan in (i, j] has error - error[i] >= negative_growth_m;
// - unlabelled otherwise.
// Where the trajectory ends before the horizon does, a scan is positive if its error has
// already grown by positive_growth_m by the end (anywhere, with `peak`), and unlabelled otherwise (its horizon is
// unseen, so it cannot be negative).
std::vector<DriftLabel> LabelDrift(const std::vector<double>& travel_m, const std::vector<double>& error_m,
                                   const DriftLabelOptions& options);

}  // namespace lsnav::actors::slam
