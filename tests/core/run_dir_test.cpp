#include "tabletop/core/run_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "tabletop/core/error.hpp"

namespace tabletop {
namespace {

namespace fs = std::filesystem;

// A fresh scratch directory for one test (unique per test and process), removed afterwards.
class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           (std::string("tabletop_run_dir_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Names of everything under `root`, relative to it.
  static std::vector<std::string> entries(const fs::path& root) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root))
      out.push_back(fs::relative(e.path(), root).string());
    std::sort(out.begin(), out.end());
    return out;
  }
  static bool has_temporary(const fs::path& root) {
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    return false;
  }
  fs::path dir_;
};

TEST_F(RunDirTest, WriteFileAtomicCreatesParentsAndReplacesContent) {
  const fs::path path = dir_ / "a" / "b" / "c.txt";
  write_file_atomic(path, "first\n");
  EXPECT_EQ(read_file(path), "first\n");
  write_file_atomic(path, "second");
  EXPECT_EQ(read_file(path), "second");
  // Binary content survives unchanged.
  const std::string binary("x\0y\r\n", 5);
  write_file_atomic(path, binary);
  EXPECT_EQ(read_file(path), binary);
  EXPECT_FALSE(has_temporary(dir_));
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"a", "a/b", "a/b/c.txt"}));
}

TEST_F(RunDirTest, ReadFileOfAMissingFileNamesIt) {
  const fs::path path = dir_ / "missing.txt";
  try {
    read_file(path);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(RunDirTest, RunIsStagedThenMovedIntoPlaceOnCommit) {
  const fs::path final_dir = dir_ / "runs" / "r1";
  RunDirectory run(final_dir, false);
  EXPECT_EQ(run.final_path(), final_dir);
  // Staged beside the final place, hidden, and the final place is still empty.
  EXPECT_TRUE(fs::is_directory(run.staging()));
  EXPECT_EQ(run.staging().parent_path(), final_dir.parent_path());
  EXPECT_EQ(run.staging().filename().string().front(), '.');
  EXPECT_FALSE(fs::exists(final_dir));
  run.write("sub/result.txt", "42\n");
  run.write("manifest.json", "{}");
  EXPECT_TRUE(fs::exists(run.staging() / "sub" / "result.txt"));
  EXPECT_FALSE(fs::exists(final_dir));
  const fs::path staging = run.staging();
  run.commit();
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(read_file(final_dir / "sub" / "result.txt"), "42\n");
  EXPECT_EQ(read_file(final_dir / "manifest.json"), "{}");
  EXPECT_FALSE(has_temporary(dir_));
}

TEST_F(RunDirTest, CommittedRunSurvivesTheDestructor) {
  const fs::path final_dir = dir_ / "r1";
  {
    RunDirectory run(final_dir, false);
    run.write("x.txt", "x");
    run.commit();
  }
  EXPECT_EQ(read_file(final_dir / "x.txt"), "x");
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"r1", "r1/x.txt"}));
}

TEST_F(RunDirTest, DestructorWithoutCommitLeavesNothing) {
  const fs::path final_dir = dir_ / "runs" / "r1";
  fs::path staging;
  {
    RunDirectory run(final_dir, false);
    staging = run.staging();
    run.write("partial.txt", "half");
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(final_dir));
  EXPECT_TRUE(fs::is_empty(dir_ / "runs"));
}

TEST_F(RunDirTest, ExistingRunWithoutForceIsAnIoError) {
  const fs::path final_dir = dir_ / "r1";
  write_file_atomic(final_dir / "old.txt", "old");
  try {
    RunDirectory run(final_dir, false);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(final_dir.string()), std::string::npos) << what;
    EXPECT_NE(what.find("--force"), std::string::npos) << what;
  }
  EXPECT_EQ(read_file(final_dir / "old.txt"), "old");
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"r1", "r1/old.txt"}));
}

TEST_F(RunDirTest, ForceReplacesTheOldRunOnlyOnCommit) {
  const fs::path final_dir = dir_ / "r1";
  write_file_atomic(final_dir / "old.txt", "old");
  {
    RunDirectory run(final_dir, true);
    run.write("new.txt", "new");
    // Until the commit the old run is intact.
    EXPECT_EQ(read_file(final_dir / "old.txt"), "old");
    EXPECT_FALSE(fs::exists(final_dir / "new.txt"));
    run.commit();
  }
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"r1", "r1/new.txt"}));
  EXPECT_EQ(read_file(final_dir / "new.txt"), "new");
}

TEST_F(RunDirTest, ForcedRunThatFailsKeepsTheOldRun) {
  const fs::path final_dir = dir_ / "r1";
  write_file_atomic(final_dir / "old.txt", "old");
  {
    RunDirectory run(final_dir, true);
    run.write("new.txt", "new");
  }
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"r1", "r1/old.txt"}));
}

}  // namespace
}  // namespace tabletop
