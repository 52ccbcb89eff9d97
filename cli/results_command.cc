#include "cli/results_command.h"

#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/results_report.h"
#include "common/io/output_file.h"

namespace lsnav::cli {
namespace {

struct ResultsFlags {
  std::vector<std::string> files;
  std::string markdown;
};

// The first evaluation field out of range ("evaluations[2].summary.rates.success: 1.5"),
// or "": the tables pool episode counts from these, so they must be counts and rates.
std::string BadEvaluation(const proto::ExperimentResult& result) {
  constexpr int kMaxEpisodes = 10'000'000;
  for (int i = 0; i < result.evaluations_size(); ++i) {
    const proto::RolloutSummary& s = result.evaluations(i).summary();
    const std::string at = "evaluations[" + std::to_string(i) + "].summary.";
    if (s.episodes() < 0 || s.episodes() > kMaxEpisodes) return at + "episodes: " + std::to_string(s.episodes());
    const std::pair<const char*, double> rates[] = {
        {"rates.success", s.rates().success()}, {"rates.collision", s.rates().collision()},
        {"rates.lost", s.rates().lost()}, {"rates.false_arrival", s.rates().false_arrival()},
        {"rates.timeout", s.rates().timeout()}, {"localisation_failure_rate", s.localisation_failure_rate()},
        {"unsafe_entry_rate", s.unsafe_entry_rate()}, {"spl", s.spl()},
        {"safe_path_within_reach_rate", s.safe_path_within_reach_rate()},
        {"success_within_reach", s.success_within_reach()}, {"success_beyond_reach", s.success_beyond_reach()}};
    for (const auto& [name, rate] : rates) {
      if (!(rate >= 0 && rate <= 1)) return at + name + ": " + std::to_string(rate) + " (a rate in [0, 1])";
    }
  }
  return "";
}

int Run(const ResultsFlags& flags) {
  std::vector<proto::ExperimentResult> results;
  for (const std::string& path : flags.files) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    proto::ExperimentResult result;
    const auto status = google::protobuf::util::JsonStringToMessage(text.str(), &result);
    if (!in || !status.ok() || result.experiment().empty()) {
      std::fprintf(stderr, "%s: not a reproduce.sh result (%s)\n", path.c_str(),
                   !in ? "cannot read it" : !status.ok() ? std::string(status.message()).c_str() : "no experiment name");
      return 1;
    }
    if (const std::string bad = BadEvaluation(result); !bad.empty()) {
      std::fprintf(stderr, "%s: not a reproduce.sh result (%s)\n", path.c_str(), bad.c_str());
      return 1;
    }
    results.push_back(std::move(result));
  }
  const std::string md = ResultTables(results);
  std::string error;
  if (flags.markdown.empty()) {
    std::fputs(md.c_str(), stdout);
  } else if (!common::WriteFileAtomically(flags.markdown, md, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void AddResultsCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<ResultsFlags>();
  CLI::App* cmd = app->add_subcommand("results", "tables of scripts/reproduce.sh's result files (Markdown)");
  cmd->add_option("files", flags->files, "result JSON files (DIR/runs/*.json)")->required();
  cmd->add_option("--markdown", flags->markdown, "write the tables to this file instead of stdout");
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
