#include "tabletop/core/trial_grid.hpp"

#include <gtest/gtest.h>

#include <set>

namespace tabletop {
namespace {

TrialGrid three_factors() {
  TrialGrid g;
  g.add_count("scene", 3)
      .add("n_free", std::vector<std::int64_t>{100, 200})
      .add("kernel", std::vector<std::string>{"SE", "NN", "RQ", "Mat3"});
  return g;
}

TEST(TrialGrid, TheFirstFactorVariesSlowestAndTheLastFastest) {
  const TrialGrid g = three_factors();
  ASSERT_EQ(g.size(), 3u * 2u * 4u);
  // i = (scene * 2 + n_free) * 4 + kernel, the decoding the studies wrote by hand before.
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto [s, f, k] = g.split<3>(i);
    EXPECT_EQ(s, i / 8);
    EXPECT_EQ(f, (i / 4) % 2);
    EXPECT_EQ(k, i % 4);
    EXPECT_EQ(g.trial({s, f, k}), i);
    EXPECT_EQ(g.position(i, 2), k);
  }
}

TEST(TrialGrid, EveryCombinationIsOneTrial) {
  const TrialGrid g = three_factors();
  std::set<std::vector<std::size_t>> seen;
  for (std::size_t i = 0; i < g.size(); ++i) seen.insert(g.positions(i));
  EXPECT_EQ(seen.size(), g.size());
}

TEST(TrialGrid, KeysFollowTheRequestedColumnOrder) {
  TrialGrid g = three_factors();
  EXPECT_EQ(g.columns(), (std::vector<std::string>{"scene", "n_free", "kernel"}));
  g.columns_in_order({"scene", "kernel", "n_free"});
  EXPECT_EQ(g.columns(), (std::vector<std::string>{"scene", "kernel", "n_free"}));
  // Trial 9: scene 1, n_free 100 (position 0), kernel NN (position 1).
  EXPECT_EQ(g.key(9), (std::vector<Cell>{std::int64_t{1}, std::string("NN"), std::int64_t{100}}));
  EXPECT_THROW(g.columns_in_order({"scene", "kernel"}), std::logic_error);
}

TEST(TrialGrid, ACompoundFactorHasSeveralKeyColumns) {
  TrialGrid g;
  g.add_compound({"object", "frame"}, {{std::string("mug"), std::string("0001")},
                                       {std::string("can"), std::string("0002")}});
  g.add("target", std::vector<std::string>{"original", "completed"});
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g.columns(), (std::vector<std::string>{"object", "frame", "target"}));
  EXPECT_EQ(g.key(3),
            (std::vector<Cell>{std::string("can"), std::string("0002"), std::string("completed")}));
  EXPECT_EQ(g.factor("frame"), 0u);
  EXPECT_EQ(g.factor("target"), 1u);
  EXPECT_THROW(g.add_compound({"x", "y"}, {{std::string("only one")}}), std::logic_error);
}

TEST(TrialGrid, DoubleValuesAreNumberCellsAndEmptyFactorsGiveNoTrials) {
  TrialGrid g;
  g.add("orientation_deg", std::vector<double>{0, 22.5});
  EXPECT_EQ(format_cell(g.key(1)[0]), "22.5");
  g.add("method", std::vector<std::string>{});
  EXPECT_EQ(g.size(), 0u);
  EXPECT_EQ(TrialGrid().size(), 0u);
  EXPECT_THROW(three_factors().positions(24), std::logic_error);
  EXPECT_THROW(three_factors().split<2>(0), std::logic_error);
  EXPECT_THROW(three_factors().add_count("scene", 2), std::logic_error);
}

}  // namespace
}  // namespace tabletop
