// docs/config/<study>.md is what `tabletop describe <study> --markdown` prints, for every study
// of the registry (a study added to the registry needs its page).
#include <gtest/gtest.h>

#include <sstream>

#include "../cli_util.hpp"
#include "tabletop/harness/runner.hpp"
#include "tabletop/studies/registry.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

TEST(ConfigDocs, EveryRegisteredStudyHasItsCurrentPage) {
  const auto& studies = studies::registry().studies();
  ASSERT_FALSE(studies.empty());
  for (const auto& study : studies) {
    std::ostringstream out;
    harness::describe_study(studies::registry(), study->name(), out, true);
    const fs::path doc = fs::path(TABLETOP_SOURCE_DIR) / "docs/config" / (study->name() + ".md");
    ASSERT_TRUE(fs::exists(doc)) << "no page for " << study->name() << ": run tabletop describe "
                                 << study->name() << " --markdown > " << doc;
    EXPECT_EQ(out.str(), slurp(doc))
        << "regenerate with: tabletop describe " << study->name() << " --markdown > " << doc;
  }
}

}  // namespace
}  // namespace tabletop::testing
