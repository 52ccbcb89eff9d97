// lsnav-actor: simulates robots and publishes sequences to the learner.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "actors/actor/auto_actor_id.h"
#include "actors/actor/distributed_actor.h"
#include "common/cli/command_line.h"
#include "common/logging/process_logger.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("lsnav-actor: steps environments with the current policy and publishes "
               "sequence transitions to the learner over Fast DDS",
               "lsnav-actor");
  lsnav::common::ConfigFlags config_flags;
  config_flags.AddTo(&app);
  std::string log_level = "info";
  lsnav::common::AddLogLevelFlag(&app, &log_level);
  lsnav::actors::ActorIdentity identity;
  std::string status_path;
  auto* id_option = app.add_option("--actor-id", identity.actor_id,
                                   "this actor's id, 0 .. num-actors - 1; without it, a hash of the machine, "
                                   "host name and process, with a hashed exploration rung");
  auto* count_option = app.add_option("--num-actors", identity.num_actors, "actors sharing the exploration ladder")
                           ->check(CLI::PositiveNumber)
                           ->needs(id_option);
  id_option->needs(count_option);
  app.add_option("--status", status_path, "rewrite this JSON file with the actor's counters every second");
  const int parse_code = lsnav::common::ParseCommandLine(&app, argc, argv);
  if (parse_code >= 0) return parse_code;
  if (id_option->count() == 0) {
    identity.actor_id = lsnav::actors::AutoActorId();
    identity.num_actors = 0;
  } else if (static_cast<int>(identity.actor_id) >= identity.num_actors) {
    std::fprintf(stderr, "--actor-id: must be below --num-actors (%d), got %u\n", identity.num_actors,
                 identity.actor_id);
    return 1;
  }

  lsnav::common::InitProcessLogger("lsnav-actor-" + std::to_string(identity.actor_id), log_level);
  lsnav::proto::ExperimentConfig config;
  std::string error;
  if (!config_flags.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  auto actor = lsnav::actors::DistributedActor::Create(config, identity, status_path, &error);
  if (actor == nullptr || !actor->Run(g_stop, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 3;
  }
  const auto status = actor->status();
  spdlog::info("stopped: {} env steps, {} episodes, {} sequences sent, {} dropped, weights v{}", status.env_steps(),
               status.episodes(), status.sequences_sent(), status.sequences_dropped(), status.weights_version());
  return 0;
}
