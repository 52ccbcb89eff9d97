#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace lsnav::tests {

// A temporary path of this test alone: CTest runs tests in parallel (and two checkouts
// may test at once), so a fixed name in /tmp would be shared.
inline std::string TempPath(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string unique = std::to_string(::getpid()) + "_" + (test ? std::string(test->name()) : "") + "_" + name;
  for (char& c : unique) {
    if (c == '/') c = '_';
  }
  return (std::filesystem::temp_directory_path() / ("lsnav_" + unique)).string();
}

}  // namespace lsnav::tests
