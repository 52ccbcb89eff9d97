#include "cli/launch/notify_pipe.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "cli/launch/child_process.h"

namespace lsnav::cli::launch {
namespace {

using namespace std::chrono_literals;

TEST(NotifyPipe, AChildsLinesArriveWholeAndItsExitEndsThePipe) {
  std::string error;
  auto pipe = NotifyPipe::Create(&error);
  ASSERT_NE(pipe, nullptr) << error;
  // Two lines, the first written in two pieces, then a pause before the child exits.
  auto child = ChildProcess::Spawn(
      "writer", {"/bin/sh", "-c", "printf DRAI >&3; sleep 0.1; printf 'NING\\nDONE\\n' >&3; sleep 0.3"}, "", &error,
      pipe->write_fd());
  ASSERT_NE(child, nullptr) << error;
  pipe->CloseWriteEnd();
  std::string line;
  ASSERT_TRUE(pipe->NextLine(5s, &line));
  EXPECT_EQ(line, "DRAINING");
  ASSERT_TRUE(pipe->NextLine(5s, &line));
  EXPECT_EQ(line, "DONE");
  EXPECT_FALSE(pipe->NextLine(20ms, &line));  // nothing more yet, and not ended
  EXPECT_FALSE(pipe->ended());
  EXPECT_FALSE(pipe->NextLine(5s, &line));
  EXPECT_TRUE(pipe->ended());
  EXPECT_TRUE(child->WaitFor(5));
}

TEST(NotifyPipe, ARunawayLineIsDroppedAndTheNextOneStillArrives) {
  std::string error;
  auto pipe = NotifyPipe::Create(&error);
  ASSERT_NE(pipe, nullptr) << error;
  auto child = ChildProcess::Spawn(
      "writer", {"/bin/sh", "-c", "head -c 100000 /dev/zero | tr '\\0' x >&3; printf '\\nDONE\\n' >&3"}, "", &error,
      pipe->write_fd());
  ASSERT_NE(child, nullptr) << error;
  pipe->CloseWriteEnd();
  std::vector<std::string> lines;
  for (std::string line; pipe->NextLine(5s, &line);) lines.push_back(line);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "DONE");
  for (const std::string& line : lines) EXPECT_LE(line.size(), 256u);
  EXPECT_TRUE(child->WaitFor(5));
}

TEST(NotifyPipe, ATimeoutWithNothingWrittenIsFalseNotEnded) {
  std::string error;
  auto pipe = NotifyPipe::Create(&error);
  ASSERT_NE(pipe, nullptr) << error;
  std::string line;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(pipe->NextLine(50ms, &line));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 50ms);
  EXPECT_FALSE(pipe->ended());
}

}  // namespace
}  // namespace lsnav::cli::launch
