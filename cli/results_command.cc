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
