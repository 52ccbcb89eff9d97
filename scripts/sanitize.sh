#!/usr/bin/env bash
# Builds lsnav with AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer into
# build-asan/ (CMake build type Sanitize) and runs the CTest label `sanitize`: the unit
# tests of every module (replay, trainer and transport among them), the fuzz test, the
# hostile peer against the sanitized executables, and the canary whose planted read must
# be reported. Any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
# The two third-party findings are turned off where they fire, with their reasons: one
# inside Fast DDS (CMakeLists.txt, LSNAV_FASTDDS_ASAN_ENV) and a leak inside libtorch on
# malformed checkpoints, for fuzz_test alone (tests/lsan_libtorch.supp); nothing else is
# suppressed.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Waiting bounds in the tests stretch by this factor (tests/time_scale.h).
export LSNAV_TEST_TIME_SCALE=3
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Sanitize >/dev/null
# The label's executables (distributed_test brings lsnav, lsnav-learner and lsnav-actor).
cmake --build build-asan -j"$(nproc)" --target common_test sim_test slam_test env_test actor_test learner_test \
  launch_test transport_test idl_test fuzz_test distributed_test asan_canary
ctest --test-dir build-asan -L sanitize --output-on-failure -j"$(nproc)"
