# libtorch stays in learner/: its headers are slow to compile and the actors never need them.
find_package(Torch REQUIRED)

add_library(lsnav_learner STATIC
  distributed_learner.cc
  n_step.cc
  policy_file.cc
  q_network.cc
  run_recorder.cc
  training_curve.cc
  replay/rate_limiter.cc
  replay/recurrent_replay.cc
  replay/sum_tree.cc
  trainer.cc
  training_run.cc)
target_link_libraries(lsnav_learner PUBLIC lsnav_common PRIVATE lsnav_transport ${TORCH_LIBRARIES})

lsnav_add_test(learner_test
  SOURCES learning_path_test.cc learning_rate_schedule_test.cc n_step_test.cc policy_file_test.cc q_network_test.cc replay/recurrent_replay_test.cc run_recorder_test.cc trainer_test.cc training_curve_test.cc
          training_run_test.cc
  LIBS lsnav_learner ${TORCH_LIBRARIES} LABELS sanitize)

add_executable(lsnav-learner learner_main.cc)
target_link_libraries(lsnav-learner PRIVATE lsnav_learner lsnav_common)

add_library(lsnav_learner_bench STATIC learner_benchmark.cc)
target_link_libraries(lsnav_learner_bench PUBLIC lsnav_learner PRIVATE ${TORCH_LIBRARIES})
