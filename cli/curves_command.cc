#include "cli/curves_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "common/io/output_file.h"
#include "learner/training_curve.h"

namespace lsnav::cli {
namespace {

struct CurvesFlags {
  std::vector<std::string> runs;
  std::string out;
  std::string title = "lsnav training curves";
};

int Run(const CurvesFlags& flags) {
  std::vector<learner::TrainingCurve> curves;
  for (const std::string& run : flags.runs) {
    const std::string log = run + "/episodes.jsonl";
    std::ifstream in(log);
    if (!in) {
      std::fprintf(stderr, "%s: cannot read the run's episode log\n", log.c_str());
      return 1;
    }
    std::filesystem::path name = std::filesystem::path(run).lexically_normal();
    if (name.filename().empty()) name = name.parent_path();  // "runs/x/" is named x too
    curves.push_back(learner::ReadTrainingCurve(in, name.filename().string()));
    if (curves.back().episodes.empty()) {
      std::fprintf(stderr, "%s: no episode records\n", log.c_str());
      return 1;
    }
  }
  std::string error;
  if (!common::WriteFileAtomically(flags.out, learner::RenderTrainingCurves(curves, flags.title), &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void AddCurvesCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<CurvesFlags>();
  CLI::App* cmd = app->add_subcommand(
      "curves", "overlay runs' success and localisation-failure curves (last 100 episodes) in one SVG");
  cmd->add_option("runs", flags->runs, "run directories (each with episodes.jsonl)")->required();
  cmd->add_option("--out", flags->out, "SVG file to write")->required();
  cmd->add_option("--title", flags->title, "the figure's title")->capture_default_str();
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
