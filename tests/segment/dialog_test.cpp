#include "tabletop/segment/dialog.hpp"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colours;
  std::vector<int> object;
};

// Two touching blocks: side by side across the view (y) or one on the other (z). The camera
// stands at x = -0.5 looking along +x.
Scene two_blocks(Placement placement, Rng& rng) {
  Scene s;
  for (int id = 0; id < 2; ++id) {
    for (int i = 0; i < 700; ++i) {
      Eigen::Vector3d p(0.5 + rng.uniform(-0.03, 0.03), 0.5 + rng.uniform(-0.03, 0.03),
                        rng.uniform(0.0, 0.08));
      if (placement == Placement::kNextTo) p.y() += id == 0 ? -0.031 : 0.031;
      if (placement == Placement::kInFrontOf) p.x() += id == 0 ? -0.031 : 0.031;
      if (placement == Placement::kOnTopOf) p.z() += id * 0.081;
      s.points.push_back(p.cast<float>());
      const std::uint8_t n = static_cast<std::uint8_t>(rng.uniform_index(12));
      s.colours.push_back(id == 0 ? Rgb{static_cast<std::uint8_t>(200 + n), 30, 30}
                                  : Rgb{30, 40, static_cast<std::uint8_t>(200 + n)});
      s.object.push_back(id);
    }
  }
  return s;
}

const Eigen::Vector3d kCamera(-0.5, 0.5, 0.6);

std::vector<int> all(std::size_t n) {
  std::vector<int> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

TEST(Dialog, PlacementBetweenReadsTheGeometry) {
  Rng rng(1);
  for (Placement p : {Placement::kNextTo, Placement::kInFrontOf, Placement::kOnTopOf}) {
    const Scene s = two_blocks(p, rng);
    std::vector<Eigen::Vector3f> a(s.points.begin(), s.points.begin() + 700);
    std::vector<Eigen::Vector3f> b(s.points.begin() + 700, s.points.end());
    EXPECT_EQ(placement_between(a, b, kCamera), p) << placement_name(p);
  }
}

TEST(Dialog, ARightPersonEndsWithTheTrueLabelling) {
  for (Placement placement : {Placement::kNextTo, Placement::kInFrontOf, Placement::kOnTopOf}) {
    Rng rng(2);
    const Scene s = two_blocks(placement, rng);
    ScriptedPerson person(s.points, s.object, kCamera, PurityParams{}, OracleParams{});
    EXPECT_EQ(person.true_count(), 2);
    const auto score = [](const std::vector<int>& h) { return h.size() > 1000 ? 0.9 : 0.1; };
    const DialogResult r =
        run_dialog(s.points, s.colours, {all(s.points.size())}, score, kCamera, person, {});
    ASSERT_EQ(r.hypotheses.size(), 2u) << placement_name(placement);
    EXPECT_EQ(r.splits, 1);
    EXPECT_TRUE(r.person_satisfied);
    for (const std::vector<int>& h : r.hypotheses) {
      const int first = s.object[h[0]];
      EXPECT_TRUE(std::all_of(h.begin(), h.end(), [&](int i) { return s.object[i] == first; }));
      EXPECT_EQ(h.size(), 700u);
    }
    ASSERT_GE(r.transcript.size(), 6u);
    EXPECT_EQ(r.transcript[0], "robot: I see 1 object.");
    EXPECT_EQ(r.transcript[1], "person: There are 2 objects.");
    EXPECT_EQ(r.transcript.back(), "person: Yes.");
    EXPECT_EQ(person.wrong_answers(), 0);
  }
}

TEST(Dialog, WrongAnswersAreInTheTranscript) {
  Rng rng(3);
  const Scene s = two_blocks(Placement::kNextTo, rng);
  OracleParams o;
  o.wrong_rate = 1.0;
  ScriptedPerson person(s.points, s.object, kCamera, PurityParams{}, o);
  const auto score = [](const std::vector<int>&) { return 0.9; };
  const DialogResult r =
      run_dialog(s.points, s.colours, {all(s.points.size())}, score, kCamera, person, {});
  EXPECT_GT(person.wrong_answers(), 0);
  // The count is one off (1 or 3), and the merged hypothesis is called right: not split.
  EXPECT_TRUE(r.transcript[1] == "person: There are 3 objects." ||
              r.transcript[1] == "person: There is 1 object.");
  EXPECT_EQ(r.splits, 0);
  // And the merged scene is called right.
  EXPECT_EQ(r.transcript.back(), "person: Yes.");
  EXPECT_TRUE(r.person_satisfied);
}

TEST(Dialog, VagueAnswersAreHandled) {
  Rng rng(4);
  const Scene s = two_blocks(Placement::kOnTopOf, rng);
  OracleParams o;
  o.vague_rate = 1.0;
  ScriptedPerson person(s.points, s.object, kCamera, PurityParams{}, o);
  const auto score = [](const std::vector<int>&) { return 0.9; };
  const DialogResult r =
      run_dialog(s.points, s.colours, {all(s.points.size())}, score, kCamera, person, {});
  EXPECT_EQ(r.transcript[1], "person: Several, I think.");
  EXPECT_EQ(r.splits, 0);  // "Maybe." is not a yes
  EXPECT_FALSE(r.person_satisfied);
  EXPECT_LE(r.questions, DialogParams{}.max_questions);
  EXPECT_EQ(person.vague_answers(), r.questions);
}

TEST(Dialog, SplitHalvesFollowThePlacement) {
  Rng rng(5);
  const Scene s = two_blocks(Placement::kOnTopOf, rng);
  const std::vector<int> halves = split_halves(s.points, Placement::kOnTopOf, kCamera);
  int agree = 0;
  for (std::size_t i = 0; i < halves.size(); ++i) agree += halves[i] == s.object[i];
  EXPECT_GE(agree, 1390);  // the box's middle is the contact, up to noise at the seam
}

TEST(Dialog, ColourNames) {
  EXPECT_EQ(colour_name({220, 20, 20}), "red");
  EXPECT_EQ(colour_name({20, 200, 30}), "green");
  EXPECT_EQ(colour_name({20, 30, 200}), "blue");
  EXPECT_EQ(colour_name({128, 128, 128}), "grey");
  EXPECT_EQ(colour_name({10, 10, 10}), "black");
  EXPECT_EQ(colour_name({240, 240, 240}), "white");
}

TEST(Dialog, BadParamsThrow) {
  OracleParams o;
  o.wrong_rate = 1.5;
  EXPECT_THROW(validate(o), DataError);
  DialogParams d;
  d.max_questions = 0;
  EXPECT_THROW(validate(d), DataError);
}

}  // namespace
}  // namespace tabletop::segment
