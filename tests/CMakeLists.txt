# System tests: they run the real executables and check what users see.
add_library(lsnav_test_process STATIC run_process.cc)
target_include_directories(lsnav_test_process PUBLIC ${PROJECT_SOURCE_DIR})

set(lsnav_bins
  LSNAV_BIN="$<TARGET_FILE:lsnav>"
  LSNAV_ACTOR_BIN="$<TARGET_FILE:lsnav-actor>"
  LSNAV_LEARNER_BIN="$<TARGET_FILE:lsnav-learner>")

lsnav_add_test(cli_test SOURCES bench_test.cc cli_test.cc eval_test.cc health_test.cc locdemo_test.cc render_test.cc results_test.cc
          rollout_test.cc train_test.cc
  LIBS lsnav_sim lsnav_test_process)
target_compile_definitions(cli_test PRIVATE ${lsnav_bins})
add_dependencies(cli_test lsnav lsnav-actor lsnav-learner)

if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  # The canary: a planted out-of-bounds read that must be reported, or the sanitizer is off.
  add_executable(asan_canary canary/asan_canary.cc)
  # UBSan's object-size check would report the read first; the canary is AddressSanitizer's.
  target_compile_options(asan_canary PRIVATE -fno-sanitize=undefined)
  add_test(NAME asan_canary_is_caught COMMAND asan_canary)
  set_tests_properties(asan_canary_is_caught PROPERTIES PASS_REGULAR_EXPRESSION "heap-buffer-overflow"
                       LABELS sanitize)
endif()

# Deterministic mutations of every loader and sample check (the hostile-input issue).
# libtorch leaks on some mutated checkpoints; lsan_libtorch.supp says where and why.
lsnav_add_test(fuzz_test SOURCES fuzz_test.cc LIBS lsnav_env lsnav_learner ${TORCH_LIBRARIES} LABELS sanitize
               ENVIRONMENT "LSAN_OPTIONS=set:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_libtorch.supp")

# The install script is idempotent: after the build it finds everything installed.
add_test(NAME install_deps_is_idempotent COMMAND ${PROJECT_SOURCE_DIR}/scripts/install-deps.sh)
set_tests_properties(install_deps_is_idempotent PROPERTIES
  PASS_REGULAR_EXPRESSION "already installed" FAIL_REGULAR_EXPRESSION "installing")

# CI runs the README's test command, word for word.
add_test(NAME ci_runs_readme_test_command
  COMMAND sh -c "cmd=$(tail -n 1 .ci/run) && grep -qxF \"$cmd\" README.md"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The distributed runtime over real Fast DDS on loopback, alone on the machine so that
# its timings (a restarted actor acting within 2 s) are its own.
add_executable(distributed_test distributed_test.cc)
target_link_libraries(distributed_test PRIVATE lsnav_child_process lsnav_transport lsnav_transport_testing lsnav_common lsnav_test_process
                      GTest::gtest_main)
target_compile_definitions(distributed_test PRIVATE ${lsnav_bins})
# DDS Security with real processes and real keys: CTest names start with "security.".
add_executable(security_test security_test.cc)
target_link_libraries(security_test PRIVATE lsnav_child_process lsnav_transport lsnav_transport_testing lsnav_common
                      lsnav_test_process GTest::gtest_main)
target_compile_definitions(security_test PRIVATE ${lsnav_bins})
add_dependencies(security_test lsnav-actor lsnav-learner)
gtest_discover_tests(security_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "security." DISCOVERY_TIMEOUT 60
                     PROPERTIES RUN_SERIAL TRUE TIMEOUT 240)
add_executable(episode_flood tools/episode_flood.cc)
target_link_libraries(episode_flood PRIVATE lsnav_transport_testing lsnav_transport lsnav_common)
target_compile_definitions(distributed_test PRIVATE LSNAV_EPISODE_FLOOD_BIN="$<TARGET_FILE:episode_flood>")
add_dependencies(distributed_test lsnav lsnav-actor lsnav-learner episode_flood)
gtest_discover_tests(distributed_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES RUN_SERIAL TRUE TIMEOUT 240)
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  # The hostile peer, and a learner shut down while its stats source is killed, against the
  # sanitized executables, in the sanitizer run's subset.
  add_test(NAME hostile_peer_sanitized COMMAND distributed_test --gtest_filter=*AHostilePeer*:*StatsSource*
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(hostile_peer_sanitized PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS sanitize
                       ENVIRONMENT_MODIFICATION "${LSNAV_FASTDDS_ASAN_ENV}")
endif()

# summary.json means the same in-process and over DDS (one formula, learner/run_recorder.h).
add_executable(summary_parity_test summary_parity_test.cc)
target_link_libraries(summary_parity_test PRIVATE lsnav_common lsnav_test_process GTest::gtest_main)
target_compile_definitions(summary_parity_test PRIVATE ${lsnav_bins})
add_dependencies(summary_parity_test lsnav lsnav-actor lsnav-learner)
gtest_discover_tests(summary_parity_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES RUN_SERIAL TRUE TIMEOUT 240)

# The compose files are valid (no Docker engine runs here; this is what can be checked),
# and the runtime image's package list covers every library the executables link.
add_test(NAME compose_files_are_valid COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compose_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(compose_files_are_valid PROPERTIES PASS_REGULAR_EXPRESSION "compose: PASS")
add_test(NAME runtime_packages_cover_the_executables
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_packages_test.sh $<TARGET_FILE_DIR:lsnav>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(runtime_packages_cover_the_executables PROPERTIES PASS_REGULAR_EXPRESSION "runtime packages: PASS")
# Its negative control: a list without Box2D must be refused, naming the library.
add_test(NAME runtime_packages_detect_a_missing_library
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_packages_test.sh $<TARGET_FILE_DIR:lsnav> --without libbox2d2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(runtime_packages_detect_a_missing_library PROPERTIES
                     PASS_REGULAR_EXPRESSION "without libbox2d2:.*libbox2d[^ ]* \\(libbox2d2\\)")

# deploy/security/make-keys.sh: signed identities, governance and permissions.
add_test(NAME dds_keys_are_made_and_signed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_keys_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(dds_keys_are_made_and_signed PROPERTIES PASS_REGULAR_EXPRESSION "dds keys: PASS")

# Learner and actor on two network namespaces joined by a veth: UDP between "hosts".
add_test(NAME multi_host_over_veth COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multi_host_test.sh $<TARGET_FILE_DIR:lsnav>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(multi_host_over_veth PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)

# Three namespaces, multicast dropped, a discovery server: the compose topology.
add_test(NAME multihost_discovery_server COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh $<TARGET_FILE_DIR:lsnav>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(multihost_discovery_server PROPERTIES RUN_SERIAL TRUE TIMEOUT 180 PASS_REGULAR_EXPRESSION "multihost: PASS")

# scripts/reproduce.sh --smoke: every experiment trained over DDS, evaluated and tabulated.
add_test(NAME reproduce_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_smoke_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reproduce_smoke PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 PASS_REGULAR_EXPRESSION "reproduce smoke: PASS")
