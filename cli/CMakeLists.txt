add_executable(lsnav lsnav_main.cc bench_command.cc calibrate_command.cc config_command.cc locdemo_command.cc
  output_file.cc render_command.cc rollout_command.cc)
target_link_libraries(lsnav PRIVATE lsnav_common lsnav_env lsnav_sim lsnav_slam)
