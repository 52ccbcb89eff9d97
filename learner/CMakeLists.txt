# libtorch stays in learner/: its headers are slow to compile and the actors never need them.
find_package(Torch REQUIRED)

add_library(lsnav_learner STATIC q_network.cc)
target_link_libraries(lsnav_learner PUBLIC lsnav_common ${TORCH_LIBRARIES})

lsnav_add_test(learner_test SOURCES q_network_test.cc LIBS lsnav_learner)

add_executable(lsnav-learner learner_main.cc)
target_link_libraries(lsnav-learner PRIVATE lsnav_common)
