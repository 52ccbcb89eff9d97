# The launcher's child processes; the system tests drive lsnav-learner and lsnav-actor with it too.
add_library(lsnav_child_process STATIC child_process.cc)
target_include_directories(lsnav_child_process PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(lsnav lsnav_main.cc bench_command.cc calibrate_command.cc config_command.cc
  distributed_training.cc
  checkpoint_policy.cc health_drive_flags.cc
  inprocess_training.cc locdemo_command.cc locmap_command.cc render_command.cc rollout_command.cc
  system_benchmark.cc train_command.cc)
target_link_libraries(lsnav PRIVATE lsnav_child_process lsnav_common lsnav_actor lsnav_env lsnav_learner lsnav_sim lsnav_slam)
add_dependencies(lsnav lsnav-actor lsnav-learner)  # lsnav train runs them
