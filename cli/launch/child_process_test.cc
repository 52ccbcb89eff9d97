#include "cli/launch/child_process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsnav::cli::launch {
namespace {

// Removed first: the child appends to its log, and a test process of an earlier run with
// the same pid left its file (seen: "to-stderr" twice).
std::string TempLog() {
  const std::string path = ::testing::TempDir() + "/child_" + std::to_string(::getpid()) + "_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".log";
  std::filesystem::remove(path);
  return path;
}

TEST(ChildProcess, ReportsItsExitCodeAndKeepsItsStderrInTheLog) {
  std::string error;
  const std::string log = TempLog();
  auto child = ChildProcess::Spawn("shell", {"/bin/sh", "-c", "echo to-stdout; echo to-stderr >&2; exit 3"}, log,
                                   &error);
  ASSERT_NE(child, nullptr) << error;
  ASSERT_TRUE(child->WaitFor(10));
  EXPECT_FALSE(child->Running());
  EXPECT_FALSE(child->exited_cleanly());
  EXPECT_EQ(child->DescribeExit(), "exited with code 3");
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "to-stderr\n");  // stdout went nowhere
}

TEST(ChildProcess, AForwardedSignalEndsItAndIsNamed) {
  std::string error;
  auto child = ChildProcess::Spawn("sleeper", {"/bin/sleep", "30"}, "", &error);
  ASSERT_NE(child, nullptr) << error;
  EXPECT_TRUE(child->Running());
  EXPECT_FALSE(child->WaitFor(0.05));
  child->Signal(SIGTERM);
  ASSERT_TRUE(child->WaitFor(10));
  EXPECT_EQ(child->DescribeExit(), "killed by signal 15 (Terminated)");
}

TEST(ChildProcess, AMissingExecutableExitsWith127) {
  std::string error;
  auto child = ChildProcess::Spawn("missing", {"/nonexistent/lsnav-nothing"}, "", &error);
  ASSERT_NE(child, nullptr) << error;
  ASSERT_TRUE(child->WaitFor(10));
  EXPECT_EQ(child->DescribeExit(), "exited with code 127");
}

}  // namespace
}  // namespace lsnav::cli::launch
