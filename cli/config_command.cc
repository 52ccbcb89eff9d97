#include "cli/config_command.h"

#include <google/protobuf/text_format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "common/cli/command_line.h"
#include "common/config/provenance.h"

namespace lsnav::cli {
namespace {

int LoadOrReport(const common::ConfigFlags& flags, proto::ExperimentConfig* config) {
  std::string error;
  if (flags.Load(config, &error)) return 0;
  std::fprintf(stderr, "%s\n", error.c_str());
  return 1;
}

}  // namespace

void AddConfigCommand(CLI::App* app, int* exit_code) {
  CLI::App* config = app->add_subcommand("config", "validate or print an experiment config");
  config->require_subcommand(0, 1);
  config->callback([config, exit_code] {
    if (config->get_subcommands().empty()) {
      std::fprintf(stderr, "lsnav config: check or print is required (see --help)\n");
      *exit_code = 2;
    }
  });

  auto check_flags = std::make_shared<common::ConfigFlags>();
  CLI::App* check = config->add_subcommand("check", "validate a config; exit 0 if valid, and print its hash (what summary.json records)");
  check_flags->AddTo(check, /*positional=*/true);
  check->callback([check_flags, exit_code] {
    proto::ExperimentConfig loaded;
    *exit_code = LoadOrReport(*check_flags, &loaded);
    if (*exit_code == 0) {
      std::printf("%s: valid (config hash %s)\n", check_flags->path().c_str(), common::ConfigHash(loaded).c_str());
    }
  });

  auto print_flags = std::make_shared<common::ConfigFlags>();
  CLI::App* print = config->add_subcommand("print", "print the effective config (overrides applied)");
  print_flags->AddTo(print, /*positional=*/true);
  print->callback([print_flags, exit_code] {
    proto::ExperimentConfig loaded;
    *exit_code = LoadOrReport(*print_flags, &loaded);
    if (*exit_code != 0) return;
    std::string text;
    google::protobuf::TextFormat::PrintToString(loaded, &text);
    std::fputs(text.c_str(), stdout);
  });
}

}  // namespace lsnav::cli
