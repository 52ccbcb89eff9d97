#include "actors/env/cell_rule_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/temp_path.h"

namespace lsnav::actors::env {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Cells 0..n-1 of a rule that holds at multiples of three, counting the calls.
void Fill(CellRuleCache* cache, int n, int* calls) {
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(cache->Get(i, [&] { ++*calls; return i % 3 == 0; }), i % 3 == 0) << i;
  }
}

TEST(CellRuleCache, ComputesEachCellOnceAndAnotherProcessReadsThemBack) {
  const std::string path = tests::TempPath("rule.cells");
  int calls = 0;
  {
    CellRuleCache cache(path, "key", 10);
    EXPECT_FALSE(cache.loaded());
    Fill(&cache, 10, &calls);
    Fill(&cache, 10, &calls);
    EXPECT_EQ(calls, 10);
    std::string error;
    ASSERT_TRUE(cache.Save(&error)) << error;
  }
  CellRuleCache again(path, "key", 10);
  EXPECT_TRUE(again.loaded());
  Fill(&again, 10, &calls);
  EXPECT_EQ(calls, 10);  // nothing recomputed
  // Nothing was computed, so nothing is written: the file stays as it was.
  const auto written = std::filesystem::last_write_time(path);
  std::string error;
  ASSERT_TRUE(again.Save(&error)) << error;
  EXPECT_EQ(std::filesystem::last_write_time(path), written);
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(entry.path().string().find(path + ".tmp"), std::string::npos) << entry.path();
  }
  std::filesystem::remove(path);
}

TEST(CellRuleCache, AFileOfAnotherKeySizeOrDamagedIsRecomputedAndRewritten) {
  const std::string path = tests::TempPath("rule.cells");
  {
    CellRuleCache cache(path, "key", 10);
    int calls = 0;
    Fill(&cache, 10, &calls);
    std::string error;
    ASSERT_TRUE(cache.Save(&error)) << error;
  }
  const std::string good = Read(path);
  const auto corrupt = [&](std::string content) { std::ofstream(path, std::ios::binary) << content; };
  std::string bad_byte = good;
  bad_byte.back() = 7;
  for (const auto& [what, content, key, cells] :
       {std::tuple{"another key", good, "other key", 10}, std::tuple{"another size", good, "key", 11},
        std::tuple{"truncated", good.substr(0, good.size() - 1), "key", 10},
        std::tuple{"a byte that is no value", bad_byte, "key", 10}, std::tuple{"empty", std::string(), "key", 10}}) {
    corrupt(content);
    CellRuleCache cache(path, key, cells);
    EXPECT_FALSE(cache.loaded()) << what;
    int calls = 0;
    Fill(&cache, cells, &calls);
    EXPECT_EQ(calls, cells) << what;
    std::string error;
    ASSERT_TRUE(cache.Save(&error)) << what << ": " << error;
    if (std::string(key) == "key" && cells == 10) {
      EXPECT_EQ(Read(path), good) << what;
    }
  }
  std::filesystem::remove(path);
}

TEST(CellRuleCache, WithoutAFileItOnlyMemoises) {
  CellRuleCache cache("", "key", 4);
  int calls = 0;
  Fill(&cache, 4, &calls);
  Fill(&cache, 4, &calls);
  EXPECT_EQ(calls, 4);
  std::string error;
  EXPECT_TRUE(cache.Save(&error)) << error;
}

TEST(CellRuleCache, AFileThatCannotBeWrittenIsOneLineNamingIt) {
  const std::string path = tests::TempPath("no_such_dir") + "/rule.cells";
  CellRuleCache cache(path, "key", 2);
  int calls = 0;
  Fill(&cache, 2, &calls);
  std::string error;
  EXPECT_FALSE(cache.Save(&error));
  EXPECT_EQ(error.find(path), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_TRUE(cache.Get(0, [] { return false; }));  // the values in memory stay
}

TEST(CellRuleCache, ACellOutsideTheGridIsAnError) {
  CellRuleCache cache("", "key", 2);
  EXPECT_THROW(cache.Get(2, [] { return true; }), std::out_of_range);
  EXPECT_THROW(cache.Get(-1, [] { return true; }), std::out_of_range);
}

}  // namespace
}  // namespace lsnav::actors::env
