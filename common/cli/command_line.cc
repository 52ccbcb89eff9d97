#include "common/cli/command_line.h"

#include <cstdio>

#include "common/config/experiment_config.h"
#include "common/logging/process_logger.h"

namespace lsnav::common {

void ConfigFlags::AddTo(CLI::App* app, bool positional) {
  app->add_option(positional ? "FILE,--config" : "--config", path_,
                  "experiment config (protobuf text format)")
      ->capture_default_str();
  app->add_option("--set", overrides_, "override one field: field.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
}

bool ConfigFlags::Load(proto::ExperimentConfig* config, std::string* error) const {
  return LoadExperimentConfig(path_, overrides_, config, error);
}

void AddLogLevelFlag(CLI::App* app, std::string* level) {
  app->add_option("--log-level", *level, "log level")
      ->check(CLI::IsMember(LogLevelNames()))
      ->capture_default_str();
}

int ParseCommandLine(CLI::App* app, int argc, char** argv) {
  try {
    app->parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app->help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app->help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app->get_name().c_str(), e.what());
    return e.get_exit_code() == 0 ? 2 : e.get_exit_code();
  }
}

}  // namespace lsnav::common
