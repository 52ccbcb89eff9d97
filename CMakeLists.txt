cmake_minimum_required(VERSION 3.25)
project(lsnav LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# scripts/sanitize.sh's build: AddressSanitizer + UndefinedBehaviorSanitizer, at -O1 with
# line tables only, which report with file:line at a fraction of -O2 -g's compile time.
set(CMAKE_CXX_FLAGS_SANITIZE
    "-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
# Debian's Fast DDS 2.9 (built with statistics) deletes each DataWriter's
# StatisticsWriterImpl through its RTPSWriter base: ASan's new-delete-type-mismatch fires
# inside libfastrtps.so, allocation and deletion both, whenever a writer is deleted. ASan
# cannot suppress one check by library, so tests that create DDS writers run without that
# check alone (the others have it, and -Wdelete-non-virtual-dtor guards our own code).
set(LSNAV_FASTDDS_ASAN_ENV "ASAN_OPTIONS=string_append::new_delete_type_mismatch=0")
add_compile_options(-Wall -Wextra)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Protobuf REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

enable_testing()
include(GoogleTest)

# Registers one GoogleTest executable per module with CTest. Label `sanitize`: the subset
# scripts/sanitize.sh runs under the sanitizers; FASTDDS: it creates DDS writers.
function(lsnav_add_test name)
  cmake_parse_arguments(ARG "FASTDDS" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  # One cache directory per build: a build's tests share the localisable field (and a
  # restarted actor reads it back), and none writes the user's own cache.
  set(properties ENVIRONMENT "LSNAV_CACHE_DIR=${CMAKE_BINARY_DIR}/cache")
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_FASTDDS)
    list(APPEND properties ENVIRONMENT_MODIFICATION "${LSNAV_FASTDDS_ASAN_ENV}")
  endif()
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT_MODIFICATION "${ARG_ENVIRONMENT}")
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ${properties})
endfunction()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(actors)
add_subdirectory(learner)
add_subdirectory(cli)
add_subdirectory(tests)
