add_library(lsnav_common STATIC
  cli/command_line.cc
  cli/json_output.cc
  config/config_override.cc
  config/config_validator.cc
  config/data_path.cc
  config/experiment_config.cc
  config/message_sanity.cc
  config/provenance.cc
  config/security_keys.cc
  config/text_proto_file.cc
  io/output_file.cc
  logging/process_logger.cc
  math/statistics.cc
  nn/beam_encoding.cc
  nn/eigen_q_network.cc
  rl/sequence_builder.cc
  rl/episode_check.cc
  rl/sequence_check.cc
  nn/network_layout.cc
  peers/credit_ledger.cc
  peers/pending_episodes.cc
  peers/session_tracker.cc
  peers/weights_follower.cc
  plot/line_chart.cc)
target_include_directories(lsnav_common PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR}/generated)
# The commit for results' provenance (config/provenance.h), refreshed at every build.
add_custom_target(lsnav_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_commit.h)
add_dependencies(lsnav_common lsnav_build_commit)
target_compile_definitions(lsnav_common PRIVATE LSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lsnav_common PUBLIC lsnav_proto spdlog::spdlog CLI11::CLI11 Eigen3::Eigen)

# The Fast DDS layer: participant, QoS and typed channels. Fast DDS types stay inside.
add_library(lsnav_transport STATIC
  transport/actor_report_channel.cc
  transport/dds_drops.cc
  transport/dds_participant.cc
  transport/episode_stats_channel.cc
  transport/rejections.cc
  transport/sequence_channel.cc
  transport/weights_channel.cc)
target_link_libraries(lsnav_transport PUBLIC lsnav_common PRIVATE lsnav_dds_types fastrtps fastcdr)

# Test support: a peer with every field under the test's control.
add_library(lsnav_transport_testing STATIC transport/hostile_peer.cc)
target_link_libraries(lsnav_transport_testing PUBLIC lsnav_transport PRIVATE lsnav_dds_types fastrtps fastcdr)

lsnav_add_test(transport_test
  SOURCES transport/actor_report_channel_test.cc transport/episode_stats_channel_test.cc transport/sequence_channel_test.cc
          transport/weights_channel_test.cc
  LIBS lsnav_transport lsnav_transport_testing LABELS sanitize FASTDDS)

lsnav_add_test(common_test
  SOURCES config/config_override_test.cc config/config_validator_test.cc
          config/experiment_config_test.cc config/message_sanity_test.cc config/provenance_test.cc config/security_keys_test.cc
          config/text_proto_file_test.cc
          io/output_file_test.cc math/statistics_test.cc nn/beam_encoding_test.cc rl/sequence_builder_test.cc rl/episode_check_test.cc rl/sequence_check_test.cc
          plot/line_chart_test.cc peers/credit_ledger_test.cc peers/pending_episodes_test.cc peers/session_tracker_test.cc peers/weights_follower_test.cc
  LIBS lsnav_common LABELS sanitize)
