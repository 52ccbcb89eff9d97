#pragma once

#include <istream>
#include <string>
#include <vector>

namespace lsnav::learner {

// A run's learning curve as the paper's Fig. 7 draws it: the success rate and the
// localisation-failure rate (LOST + FALSE_ARRIVAL) over the last 100 episodes (fewer
// before the 100th), against the episode count.
struct TrainingCurve {
  std::string name;
  std::vector<double> episodes, success, localisation_failure;
};

// The curve of an episodes.jsonl log. Long runs are thinned to at most `max_points`.
TrainingCurve ReadTrainingCurve(std::istream& episodes, const std::string& name, int max_points = 1000);

// One SVG with a success panel and a localisation-failure panel, each run one colour,
// so several seeds overlay.
std::string RenderTrainingCurves(const std::vector<TrainingCurve>& runs, const std::string& title);

}  // namespace lsnav::learner
