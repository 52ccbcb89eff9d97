#include "common/io/output_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsnav::common {
namespace {

std::string Read(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

TEST(OutputFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("output_file_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/status.json";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(path, "first", &error)) << error;
  ASSERT_TRUE(WriteFileAtomically(path, "second", &error)) << error;
  EXPECT_EQ(Read(path), "second");
  EXPECT_FALSE(std::filesystem::exists(TemporaryPathFor(path)));
  std::filesystem::remove_all(dir);
}

TEST(OutputFile, AFailedCommitIsOneLineAndRemovesTheTemporary) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("output_file_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  const std::string temporary = dir + "/checkpoint.pt.tmp";
  std::ofstream(temporary) << "data";
  std::string error;
  EXPECT_FALSE(CommitFile(temporary, dir + "/no/such/dir/checkpoint.pt", &error));
  EXPECT_NE(error.find("checkpoint.pt: cannot write file"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_FALSE(WriteFileAtomically(dir + "/no/such/dir/x.json", "x", &error));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lsnav::common
