add_executable(lsnav lsnav_main.cc config_command.cc)
target_link_libraries(lsnav PRIVATE lsnav_common)
