#include "cli/results_report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>

#include "common/math/statistics.h"

namespace lsnav::cli {
namespace {

using Runs = std::vector<const proto::ExperimentResult*>;

int Rank(const std::string& experiment) {
  static const char* const kOrder[] = {"full", "no_rlost", "no_rlost_geodesic", "mlp", "ground_truth"};
  const int n = static_cast<int>(std::size(kOrder));
  for (int i = 0; i < n; ++i) {
    if (experiment == kOrder[i]) return i;
  }
  return n;
}

const proto::RolloutSummary* Find(const proto::ExperimentResult& run, const std::string& evaluation) {
  for (const proto::NamedEvaluation& e : run.evaluations()) {
    if (e.name() == evaluation) return &e.summary();
  }
  return nullptr;
}

// "mean (seed a / seed b / ...)" of a per-run value, in percent or as it is.
std::string Cell(const std::vector<double>& values, bool percent) {
  if (values.empty()) return "–";
  double mean = 0;
  for (double v : values) mean += v;
  mean /= values.size();
  auto show = [&](double v) {
    return percent ? fmt::format("{:.1f}", 100 * v) : std::fabs(v) >= 100 ? fmt::format("{:.0f}", v) : fmt::format("{:.3g}", v);
  };
  std::string cell = "**" + show(mean) + "**";
  if (values.size() > 1) {
    std::string each;
    for (double v : values) each += (each.empty() ? "" : " / ") + show(v);
    cell += " (" + each + ")";
  }
  return cell;
}

// Pooled over seeds: hits and episodes of one rate of one evaluation.
std::pair<int, int> Pooled(const Runs& runs, const std::string& evaluation,
                           const std::function<double(const proto::RolloutSummary&)>& rate) {
  int hits = 0, trials = 0;
  for (const proto::ExperimentResult* run : runs) {
    if (const proto::RolloutSummary* s = Find(*run, evaluation)) {
      hits += static_cast<int>(std::lround(rate(*s) * s->episodes()));
      trials += s->episodes();
    }
  }
  return {hits, trials};
}

std::string Comparison(const std::map<std::string, Runs>& by, const std::string& a, const std::string& b,
                       const std::string& evaluation, const std::string& what,
                       const std::function<double(const proto::RolloutSummary&)>& rate) {
  if (!by.count(a) || !by.count(b)) return "";
  const auto [ha, na] = Pooled(by.at(a), evaluation, rate);
  const auto [hb, nb] = Pooled(by.at(b), evaluation, rate);
  if (na == 0 || nb == 0) return "";
  const common::RateInterval ci = common::DifferenceInterval(ha, na, hb, nb);
  const double d = static_cast<double>(ha) / na - static_cast<double>(hb) / nb;
  return fmt::format("- {} on `{}`, {} − {}: {:+.1f} points, 95% interval [{:+.1f}, {:+.1f}] ({} of {} vs {} of {} "
                     "episodes, seeds pooled): {}\n",
                     what, evaluation, a, b, 100 * d, 100 * ci.low, 100 * ci.high, ha, na, hb, nb,
                     ci.low > 0 || ci.high < 0 ? "significant at 5%" : "not significant at 5%");
}

}  // namespace

std::string ResultTables(const std::vector<proto::ExperimentResult>& results) {
  std::map<std::string, Runs> by;
  std::vector<std::string> evaluations;
  for (const proto::ExperimentResult& r : results) {
    by[r.experiment()].push_back(&r);
    for (const proto::NamedEvaluation& e : r.evaluations()) {
      if (std::find(evaluations.begin(), evaluations.end(), e.name()) == evaluations.end()) {
        evaluations.push_back(e.name());
      }
    }
  }
  std::vector<std::string> order;
  for (const auto& [name, runs] : by) order.push_back(name);
  std::stable_sort(order.begin(), order.end(), [](const std::string& a, const std::string& b) { return Rank(a) < Rank(b); });
  for (auto& [name, runs] : by) {
    std::sort(runs.begin(), runs.end(), [](auto* a, auto* b) { return a->seed() < b->seed(); });
  }

  std::string md = "### Training (last 100 training episodes, with exploration)\n\n"
                   "| experiment | seeds | episodes | minutes | success | localisation failure | commit |\n"
                   "|---|---|---|---|---|---|---|\n";
  for (const std::string& name : order) {
    std::vector<double> episodes, minutes, success, failure;
    std::string seeds;
    std::vector<std::string> commits;
    for (const proto::ExperimentResult* r : by[name]) {
      const proto::TrainingSummary& t = r->training();
      seeds += (seeds.empty() ? "" : ", ") + std::to_string(r->seed());
      // Shortened, but a run built from uncommitted changes still says so.
      const std::string dirty = "-dirty";
      const bool is_dirty = t.commit().size() > dirty.size() &&
                            t.commit().compare(t.commit().size() - dirty.size(), dirty.size(), dirty) == 0;
      const std::string commit = t.commit().substr(0, 12) + (is_dirty ? dirty : "");
      if (std::find(commits.begin(), commits.end(), commit) == commits.end()) commits.push_back(commit);
      episodes.push_back(static_cast<double>(t.episodes()));
      minutes.push_back(t.wall_seconds() / 60);
      success.push_back(t.success_rate_last_100());
      failure.push_back(t.lost_rate_last_100() + t.false_arrival_rate_last_100());
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", name, seeds, Cell(episodes, false),
                      Cell(minutes, false), Cell(success, true), Cell(failure, true),
                      fmt::join(commits, ", "));
  }
  for (const std::string& evaluation : evaluations) {
    md += fmt::format(
        "\n### `{}` (rates in %: mean over seeds, then each seed)\n\n"
        "| experiment | episodes per seed | success | localisation failure | collision | timeout | unsafe entry | SPL |\n"
        "|---|---|---|---|---|---|---|---|\n",
        evaluation);
    for (const std::string& name : order) {
      std::vector<double> success, failure, collision, timeout, unsafe, spl;
      int episodes = 0;
      for (const proto::ExperimentResult* r : by[name]) {
        const proto::RolloutSummary* s = Find(*r, evaluation);
        if (s == nullptr) continue;
        episodes = s->episodes();
        success.push_back(s->rates().success());
        failure.push_back(s->localisation_failure_rate());
        collision.push_back(s->rates().collision());
        timeout.push_back(s->rates().timeout());
        unsafe.push_back(s->unsafe_entry_rate());
        spl.push_back(s->spl());
      }
      if (success.empty()) continue;
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", name, episodes, Cell(success, true),
                        Cell(failure, true), Cell(collision, true), Cell(timeout, true), Cell(unsafe, true),
                        Cell(spl, false));
    }
  }
  const auto unsafe_entry = [](const proto::RolloutSummary& s) { return s.unsafe_entry_rate(); };
  // The must-shows that compare two experiments: 3a (both r_lost ablations), 4 and 5.
  const std::string comparisons =
      Comparison(by, "no_rlost", "full", "corridor", "unsafe entry", unsafe_entry) +
      Comparison(by, "no_rlost_geodesic", "full", "corridor", "unsafe entry", unsafe_entry) +
      Comparison(by, "full", "mlp", "corridor", "success",
                 [](const proto::RolloutSummary& s) { return s.rates().success(); }) +
      Comparison(by, "ground_truth", "full", "train", "localisation failure",
                 [](const proto::RolloutSummary& s) { return s.localisation_failure_rate(); });
  if (!comparisons.empty()) md += "\n### Comparisons\n\n" + comparisons;
  return md;
}

}  // namespace lsnav::cli
