// The recorded-scene selection every recorded mode shares: recorded.files (names and globs),
// recorded.every and recorded.max_scenes, in that order, over the folder's natural order.
#include "recorded/recorded_scenes.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "height_maps/options.hpp"
#include "options_util.hpp"
#include "segment_entropy/options.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::recorded {
namespace {

namespace fs = std::filesystem;

class RecordedSelection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "tabletop_recorded_selection";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (int i = 0; i < 12; ++i) std::ofstream(dir_ / ("learn" + std::to_string(i) + ".pcd"));
    std::ofstream(dir_ / "notes.txt");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The selected file names for the recorded keys in `yaml` (indented under recorded:).
  std::vector<std::string> select(const std::string& yaml) const {
    const Params p = testing::resolve_options(
        segment_entropy::options(),
        "sources: [mosd]\nrecorded:\n  dir: " + dir_.string() + "\n" + yaml);
    const segment_entropy::Options o = segment_entropy::options().parse(p);
    std::vector<std::string> names;
    for (const fs::path& f : files(o.recorded.mosd, harness::RunEnv{}, p))
      names.push_back(f.filename().string());
    return names;
  }

  fs::path dir_;
};

TEST_F(RecordedSelection, NamesGlobsStrideAndCapApplyInOrder) {
  EXPECT_EQ(select("").size(), 12u);
  // Natural order: learn2 before learn10.
  EXPECT_EQ(select("  files: [learn1*.pcd, learn2.pcd]\n"),
            (std::vector<std::string>{"learn1.pcd", "learn2.pcd", "learn10.pcd", "learn11.pcd"}));
  EXPECT_EQ(select("  every: 5\n"),
            (std::vector<std::string>{"learn0.pcd", "learn5.pcd", "learn10.pcd"}));
  EXPECT_EQ(select("  files: ['learn1*']\n  every: 2\n  max_scenes: 1\n"),
            (std::vector<std::string>{"learn1.pcd"}));
  EXPECT_EQ(select("  every: 4\n  max_scenes: 2\n"),
            (std::vector<std::string>{"learn0.pcd", "learn4.pcd"}));
}

TEST_F(RecordedSelection, APatternMatchingNothingIsAConfigErrorNamingIt) {
  try {
    select("  files: [learn3.pcd, kitchen*.pcd]\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("recorded.files"), std::string::npos) << what;
    EXPECT_NE(what.find("kitchen*.pcd"), std::string::npos) << what;
  }
  EXPECT_THROW(select("  every: 0\n"), ConfigError);
}

// recorded.file names a file of recorded.dir, not a path out of it.
TEST_F(RecordedSelection, AFileOutsideTheFolderIsAConfigError) {
  for (const std::string bad : {"../learn1.pcd", "/etc/passwd", "sub/learn1.pcd"}) {
    const Params p = testing::resolve_options(
        height_maps::options(),
        "source: recorded\nrecorded:\n  dir: " + dir_.string() + "\n  file: '" + bad + "'\n");
    const height_maps::Options o = height_maps::options().parse(p);
    try {
      files(o.recorded.folder, harness::RunEnv{}, p);
      FAIL() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("recorded.file: '" + bad +
                                           "' is not a plain file name in recorded.dir"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace tabletop::studies::recorded
