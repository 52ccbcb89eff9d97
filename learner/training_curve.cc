#include "learner/training_curve.h"

#include <algorithm>

#include "common/plot/line_chart.h"
#include "learner/episode_log.h"
#include "learner/outcome_window.h"

namespace lsnav::learner {

TrainingCurve ReadTrainingCurve(std::istream& episodes, const std::string& name, int max_points) {
  TrainingCurve all{name, {}, {}, {}};
  OutcomeWindow window;
  ForEachEpisodeRecord(episodes, [&](const proto::EpisodeRecord& record) {
    window.Add(record.outcome());
    all.episodes.push_back(static_cast<double>(all.episodes.size() + 1));
    all.success.push_back(window.Rate(proto::SUCCESS));
    all.localisation_failure.push_back(window.Rate(proto::LOST) + window.Rate(proto::FALSE_ARRIVAL));
  });
  const size_t n = all.episodes.size();
  const size_t stride = std::max<size_t>(1, (n + max_points - 1) / std::max(1, max_points));
  if (stride == 1) return all;
  TrainingCurve thinned{name, {}, {}, {}};
  for (size_t i = 0; i < n; i += stride) {
    const size_t k = std::min(i + stride, n) - 1;  // keep each stride's last point: the final one is the run's end
    thinned.episodes.push_back(all.episodes[k]);
    thinned.success.push_back(all.success[k]);
    thinned.localisation_failure.push_back(all.localisation_failure[k]);
  }
  return thinned;
}

std::string RenderTrainingCurves(const std::vector<TrainingCurve>& runs, const std::string& title) {
  static const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                         "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  common::LineChart success("success rate, last 100 episodes", "episodes");
  common::LineChart failure("localisation failure (LOST + false arrival), last 100 episodes", "episodes");
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string colour = kColours[i % (sizeof(kColours) / sizeof(kColours[0]))];
    success.AddSeries(runs[i].name, runs[i].episodes, runs[i].success, colour);
    failure.AddSeries(runs[i].name, runs[i].episodes, runs[i].localisation_failure, colour);
  }
  success.AddHorizontal("85%", 0.85, "#000000");
  for (common::LineChart* chart : {&success, &failure}) chart->SetYRange(0, 1);
  return common::StackCharts({&success, &failure}, title);
}

}  // namespace lsnav::learner
