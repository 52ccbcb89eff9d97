add_executable(lsnav-learner learner_main.cc)
target_link_libraries(lsnav-learner PRIVATE lsnav_common)
