# The launcher's child processes; the system tests drive lsnav-learner and lsnav-actor with it too.
add_library(lsnav_child_process STATIC launch/child_process.cc)
target_include_directories(lsnav_child_process PUBLIC ${PROJECT_SOURCE_DIR})

# The launcher: `lsnav train`'s two ways of running (in-process, and lsnav-learner plus
# lsnav-actor processes), supervision and the merging of the children's reports.
add_library(lsnav_launch STATIC
  launch/actor_reports.cc
  launch/distributed_training.cc
  launch/inprocess_link.cc
  launch/inprocess_training.cc
  launch/notify_pipe.cc)
target_link_libraries(lsnav_launch PUBLIC lsnav_child_process lsnav_actor lsnav_learner lsnav_common)

lsnav_add_test(launch_test SOURCES launch/actor_reports_test.cc launch/child_process_test.cc launch/notify_pipe_test.cc
  LIBS lsnav_launch LABELS sanitize)

# Benchmarks stay out of the production libraries.
add_library(lsnav_launch_bench STATIC launch/restart_benchmark.cc launch/system_benchmark.cc)
target_link_libraries(lsnav_launch_bench PUBLIC lsnav_launch)

add_executable(lsnav lsnav_main.cc bench_command.cc calibrate_command.cc config_command.cc
  checkpoint_policy.cc curves_command.cc eval_command.cc health_drive_flags.cc results_command.cc results_report.cc rollout_report.cc
  locdemo_command.cc locmap_command.cc render_command.cc rollout_command.cc train_command.cc)
target_link_libraries(lsnav PRIVATE lsnav_launch lsnav_launch_bench lsnav_actors_bench lsnav_learner_bench lsnav_common lsnav_actor lsnav_env
                      lsnav_learner lsnav_sim lsnav_slam)
add_dependencies(lsnav lsnav-actor lsnav-learner)  # lsnav train runs them
