#include "tabletop/core/options.hpp"

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"

namespace tabletop {
namespace {

enum class Source { kSynthetic, kRecorded };

struct Camera {
  double fov_deg = 45.0;
  int observations = 3;
};

struct Options {
  Source source = Source::kSynthetic;
  std::size_t scenes = 100;
  bool optimise = true;
  std::string dir = "mosd/learn";
  Camera camera;
  std::vector<std::string> kernels{"SE", "NN"};
  std::vector<int> free_samples{200, 400};
  std::vector<double> yaw_deg{0, 45, -45};
};

const OptionSchema<Options>& schema() {
  static const OptionSchema<Options> s = [] {
    OptionSchema<Options> s;
    s.add_enum("source", {{"synthetic", Source::kSynthetic}, {"recorded", Source::kRecorded}},
               "Where the scenes come from.", &Options::source);
    s.when("source", "synthetic", [&] {
      s.add("scenes", {1, 1000}, "Number of scenes.", &Options::scenes);
      s.add("camera.fov_deg", {1, 179}, "Field of view [deg].", &Options::camera, &Camera::fov_deg);
      s.add("camera.observations", {1, 20}, "Observations.", &Options::camera,
            &Camera::observations);
    });
    s.add("optimise", "Learn the hyperparameters.", &Options::optimise);
    s.when("source", "recorded", [&] { s.add("dir", "Folder of clouds.", &Options::dir); });
    s.add_choice("kernels", {"SE", "NN", "RQ"}, "Kernels.", &Options::kernels);
    s.add("free_samples", {1, 100000}, "Free samples.", &Options::free_samples);
    s.add("yaw_deg", {-360, 360}, "Initial yaws [deg].", &Options::yaw_deg);
    return s;
  }();
  return s;
}

Options parse(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return schema().parse(resolve_params_text(schema().params(), yaml, "test.yaml", overrides));
}

TEST(OptionSchema, DefaultsComeFromTheStructsInitialValues) {
  const auto& specs = schema().params().specs();
  ASSERT_EQ(specs.size(), 9u);
  EXPECT_EQ(specs[0].key, "source");
  EXPECT_EQ(specs[0].choices, (std::vector<std::string>{"synthetic", "recorded"}));
  EXPECT_EQ(format_value(specs[0].default_value), "synthetic");
  EXPECT_EQ(format_value(specs[2].default_value), "45");
  EXPECT_EQ(specs[2].type, ParamType::kDouble);
  EXPECT_EQ(specs[3].type, ParamType::kInt);
  EXPECT_EQ(specs[4].type, ParamType::kBool);
  EXPECT_EQ(format_value(specs[6].default_value), "[SE, NN]");
  EXPECT_EQ(specs[7].type, ParamType::kIntList);
  EXPECT_EQ(format_value(specs[8].default_value), "[0, 45, -45]");
  EXPECT_EQ(specs[2].constraint(), "[1, 179]");
}

TEST(OptionSchema, ConditionsApplyToTheKeysOfTheirGroupOnly) {
  const auto& specs = schema().params().specs();
  EXPECT_EQ(specs[1].active_if_key, "source");
  EXPECT_EQ(specs[3].active_if_value, "synthetic");
  EXPECT_EQ(specs[4].active_if_key, "");
  EXPECT_EQ(specs[5].active_if_value, "recorded");
  EXPECT_THROW(parse("source: recorded\nscenes: 3\n"), ConfigError);
}

TEST(OptionSchema, ParseFillsEveryFieldFromTheResolvedValues) {
  const Options d = parse("optimise: true\n");
  EXPECT_EQ(d.scenes, 100u);
  EXPECT_EQ(d.camera.observations, 3);
  const Options o = parse(
      "scenes: 7\ncamera:\n  fov_deg: 60\noptimise: false\nkernels: [RQ]\nfree_samples: [5, 6]\n",
      {"yaw_deg=[10]", "camera.observations=2"});
  EXPECT_EQ(o.source, Source::kSynthetic);
  EXPECT_EQ(o.scenes, 7u);
  EXPECT_EQ(o.camera.fov_deg, 60.0);
  EXPECT_EQ(o.camera.observations, 2);
  EXPECT_FALSE(o.optimise);
  EXPECT_EQ(o.kernels, std::vector<std::string>{"RQ"});
  EXPECT_EQ(o.free_samples, (std::vector<int>{5, 6}));
  EXPECT_EQ(o.yaw_deg, std::vector<double>{10});
  const Options r = parse("source: recorded\ndir: elsewhere\n");
  EXPECT_EQ(r.source, Source::kRecorded);
  EXPECT_EQ(r.dir, "elsewhere");
}

TEST(OptionSchema, BadValuesAreTheParsersConfigErrors) {
  EXPECT_THROW(parse("scenes: 0\n"), ConfigError);
  EXPECT_THROW(parse("kernels: [SEard]\n"), ConfigError);
  EXPECT_THROW(parse("source: simulated\n"), ConfigError);
  EXPECT_THROW(parse("camera:\n  fov: 3\n"), ConfigError);
}

TEST(OptionSchema, NestedConditionsAreALogicError) {
  OptionSchema<Options> s;
  EXPECT_THROW(s.when("source", "synthetic", [&] { s.when("optimise", "true", [] {}); }),
               std::logic_error);
}

}  // namespace
}  // namespace tabletop
