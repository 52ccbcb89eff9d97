add_executable(lsnav-actor actor_main.cc)
target_link_libraries(lsnav-actor PRIVATE lsnav_common)
