#include "tabletop/core/params.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop {
namespace {

// Every kind of declaration, two levels of sections and one conditional key. The expected error
// messages below depend on this declaration order (it is the order of "valid keys" lists).
ParamSchema test_schema() {
  ParamSchema s;
  s.add_int("seed", 7, 0, std::nullopt, "master seed")
      .add_string("name", "run", "run name")
      .add_bool("verbose", false, "log more")
      .add_choice("gp.method", "laplace", {"laplace", "ep"}, "approximate inference")
      .add_choice_list("gp.kernels", {"SE", "NN"}, {"SE", "NN", "M32"}, "kernels to compare")
      .add_double("gp.noise", 0.1, 0.0, 1.0, "label noise")
      .add_int("gp.ep_sweeps", 20, 1, 100, "EP sweeps")
      .only_if("gp.method", "ep")
      .add_int_list("grid.sizes", {32, 64}, 1, 1024, "grid sizes")
      .add_double_list("grid.scales", {0.5, 1.0}, 0.0, std::nullopt, "length scales")
      .add_int("a.b", 1, std::nullopt, std::nullopt, "nested int")
      .add_double("a.c.d", 2.5, std::nullopt, std::nullopt, "deeper double");
  return s;
}

Params resolve(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return resolve_params_text(test_schema(), yaml, "test.yaml", overrides);
}

// The message of the ConfigError that resolving `yaml` throws, or "" when it resolves.
std::string config_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    resolve(yaml, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamsTest, DefaultsFillEveryUnsetKey) {
  const ParamSchema schema = test_schema();
  const Params p = resolve_params_text(schema, "seed: 3\n", "test.yaml", {});
  EXPECT_EQ(p.get_int("seed"), 3);
  EXPECT_EQ(p.origin("seed"), "test.yaml:1");
  EXPECT_TRUE(p.was_set("seed"));
  for (const ParamSpec& spec : schema.specs()) {
    if (spec.key == "seed") continue;
    EXPECT_FALSE(p.was_set(spec.key)) << spec.key;
    EXPECT_EQ(p.origin(spec.key), "default") << spec.key;
    EXPECT_TRUE(p.value(spec.key) == spec.default_value) << spec.key;
  }
  EXPECT_EQ(p.get_string("name"), "run");
  EXPECT_FALSE(p.get_bool("verbose"));
  EXPECT_EQ(p.get_string("gp.method"), "laplace");
  EXPECT_EQ(p.get_string_list("gp.kernels"), (std::vector<std::string>{"SE", "NN"}));
  EXPECT_EQ(p.get_double("gp.noise"), 0.1);
  EXPECT_EQ(p.get_int_list("grid.sizes"), (std::vector<std::int64_t>{32, 64}));
  EXPECT_EQ(p.get_double_list("grid.scales"), (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(p.get_double("a.c.d"), 2.5);
}

TEST(ParamsTest, ParsesEveryType) {
  const Params p = resolve(
      "seed: 12\n"
      "name: hello world\n"
      "verbose: true\n"
      "gp:\n"
      "  method: ep\n"
      "  kernels: [M32, SE]\n"
      "  noise: 1e-3\n"
      "grid:\n"
      "  sizes: [8, 1024]\n"
      "  scales: [0.25, 2]\n"
      "a:\n"
      "  b: 9007199254740993\n"
      "  c:\n"
      "    d: -4\n");
  EXPECT_EQ(p.get_int("seed"), 12);
  EXPECT_EQ(p.get_string("name"), "hello world");
  EXPECT_TRUE(p.get_bool("verbose"));
  EXPECT_EQ(p.get_string("gp.method"), "ep");
  EXPECT_EQ(p.get_string_list("gp.kernels"), (std::vector<std::string>{"M32", "SE"}));
  EXPECT_EQ(p.get_double("gp.noise"), 1e-3);
  EXPECT_EQ(p.get_int_list("grid.sizes"), (std::vector<std::int64_t>{8, 1024}));
  EXPECT_EQ(p.get_double_list("grid.scales"), (std::vector<double>{0.25, 2.0}));
  // 2^53 + 1 is not a double: integers must be parsed as integers.
  EXPECT_EQ(p.get_int("a.b"), std::int64_t{9007199254740993});
  EXPECT_EQ(p.get_double("a.c.d"), -4.0);
  EXPECT_EQ(p.origin("gp.kernels"), "test.yaml:6");
  EXPECT_EQ(p.origin("a.c.d"), "test.yaml:14");
}

TEST(ParamsTest, QuotedScalarsAreStrings) {
  const Params p = resolve("name: '007'\n");
  EXPECT_EQ(p.get_string("name"), "007");
  // A quoted null word is a string, not a missing value.
  EXPECT_EQ(resolve("name: \"null\"\n").get_string("name"), "null");
}

TEST(ParamsTest, RangeBoundsAreInclusive) {
  const Params p = resolve("gp:\n  noise: 0\ngrid:\n  sizes: [1, 1024]\n  scales: [0]\n");
  EXPECT_EQ(p.get_double("gp.noise"), 0.0);
  EXPECT_EQ(p.get_int_list("grid.sizes"), (std::vector<std::int64_t>{1, 1024}));
  EXPECT_EQ(resolve("gp:\n  noise: 1\n").get_double("gp.noise"), 1.0);
}

TEST(ParamsTest, SingleScalarStandsForOneElementList) {
  const Params p = resolve("gp:\n  kernels: M32\ngrid:\n  sizes: 16\n", {"grid.scales=2.5"});
  EXPECT_EQ(p.get_string_list("gp.kernels"), (std::vector<std::string>{"M32"}));
  EXPECT_EQ(p.get_int_list("grid.sizes"), (std::vector<std::int64_t>{16}));
  EXPECT_EQ(p.get_double_list("grid.scales"), (std::vector<double>{2.5}));
}

TEST(ParamsTest, OverridesReplaceFileValuesAndDefaults) {
  const Params p = resolve("gp:\n  kernels: [M32]\na:\n  b: 2\n",
                           {"gp.kernels=[SE, NN]", "a.b=3", "name=x=y", "verbose=true"});
  EXPECT_EQ(p.get_string_list("gp.kernels"), (std::vector<std::string>{"SE", "NN"}));
  EXPECT_EQ(p.get_int("a.b"), 3);
  // Only the first '=' separates the key.
  EXPECT_EQ(p.get_string("name"), "x=y");
  EXPECT_TRUE(p.get_bool("verbose"));
  EXPECT_EQ(p.origin("gp.kernels"), "--set");
  EXPECT_EQ(p.origin("a.b"), "--set");
  EXPECT_TRUE(p.was_set("verbose"));
  EXPECT_FALSE(p.was_set("seed"));
}

TEST(ParamsTest, ToYamlRoundTripsEveryValue) {
  const ParamSchema schema = test_schema();
  const Params p = resolve_params_text(schema,
                                       "seed: 123\n"
                                       "name: \"hello: world # not a comment\"\n"
                                       "verbose: true\n"
                                       "gp:\n"
                                       "  method: ep\n"
                                       "  kernels: [M32, SE]\n"
                                       "  noise: 0.30000000000000004\n"
                                       "  ep_sweeps: 5\n"
                                       "grid:\n"
                                       "  sizes: [16]\n"
                                       "  scales: [1e-300, 0.1, 2]\n"
                                       "a:\n"
                                       "  b: -9007199254740993\n"
                                       "  c:\n"
                                       "    d: 1e+20\n",
                                       "test.yaml", {});
  const std::string yaml = p.to_yaml(schema);
  const Params back = resolve_params_text(schema, yaml, "round.yaml", {});
  for (const ParamSpec& spec : schema.specs()) {
    EXPECT_TRUE(back.value(spec.key) == p.value(spec.key))
        << spec.key << ": " << format_value(back.value(spec.key)) << " vs "
        << format_value(p.value(spec.key)) << "\n"
        << yaml;
    EXPECT_TRUE(back.was_set(spec.key)) << spec.key;
  }
  EXPECT_EQ(back.get_string("name"), "hello: world # not a comment");
  EXPECT_EQ(back.get_double("gp.noise"), 0.1 + 0.2);
  EXPECT_EQ(back.get_double_list("grid.scales"), (std::vector<double>{1e-300, 0.1, 2.0}));
}

TEST(ParamsTest, ConditionalKeyIsAcceptedWhenItsConditionHolds) {
  EXPECT_EQ(resolve("gp:\n  method: ep\n  ep_sweeps: 5\n").get_int("gp.ep_sweeps"), 5);
  EXPECT_EQ(resolve("gp:\n  ep_sweeps: 5\n", {"gp.method=ep"}).get_int("gp.ep_sweeps"), 5);
  // Unset, it keeps its default whatever the condition.
  EXPECT_EQ(resolve("seed: 1\n").get_int("gp.ep_sweeps"), 20);
}

TEST(ParamsTest, ConditionalKeySetButUnusedIsAnError) {
  EXPECT_EQ(config_error("gp:\n  method: laplace\n  ep_sweeps: 5\n"),
            "test.yaml:3: gp.ep_sweeps: is set but unused: it applies only when gp.method is "
            "'ep', and gp.method is 'laplace'");
  EXPECT_EQ(config_error("seed: 1\n", {"gp.ep_sweeps=5"}),
            "--set: gp.ep_sweeps: is set but unused: it applies only when gp.method is 'ep', and "
            "gp.method is 'laplace'");
}

TEST(ParamsTest, UnknownKeySuggestsTheClosestKey) {
  EXPECT_EQ(config_error("seed: 3\ngp:\n  kernal: [SE]\n"),
            "test.yaml:3: gp.kernal: unknown key; did you mean 'gp.kernels'? (valid keys under "
            "'gp': method, kernels, noise, ep_sweeps)");
  EXPECT_EQ(config_error("sead: 1\n"),
            "test.yaml:1: sead: unknown key; did you mean 'seed'? (valid keys: seed, name, "
            "verbose, gp, grid, a)");
  EXPECT_EQ(config_error("a:\n  c:\n    e: 1\n"),
            "test.yaml:3: a.c.e: unknown key; did you mean 'a.c.d'? (valid keys under 'a.c': d)");
  EXPECT_EQ(config_error("seed: 1\n", {"gp.kernal=SE"}),
            "--set: gp.kernal: unknown key; did you mean 'gp.kernels'? (valid keys under 'gp': "
            "method, kernels, noise, ep_sweeps)");
}

// A key starting with a dot had looped forever looking for its section (found by tests/fuzz).
TEST(ParamsTest, AKeyStartingWithADotIsAnUnknownKey) {
  const std::string e = config_error(".x: 1\n");
  EXPECT_EQ(e.rfind("test.yaml:1: .x: unknown key", 0), 0u) << e;
}

TEST(ParamsTest, UnknownKeyFarFromEveryKeyHasNoSuggestion) {
  EXPECT_EQ(config_error("zzzzzz: 1\n"),
            "test.yaml:1: zzzzzz: unknown key (valid keys: seed, name, verbose, gp, grid, a)");
}

TEST(ParamsTest, WrongTypeErrors) {
  EXPECT_EQ(config_error("seed: abc\n"), "test.yaml:1: seed: 'abc' is not an integer");
  EXPECT_EQ(config_error("seed: 2.5\n"), "test.yaml:1: seed: '2.5' is not an integer");
  EXPECT_EQ(config_error("seed: \"3\"\n"), "test.yaml:1: seed: '3' is not an integer");
  EXPECT_EQ(config_error("verbose: yes\n"),
            "test.yaml:1: verbose: 'yes' is not a boolean (true or false)");
  EXPECT_EQ(config_error("verbose: 'true'\n"),
            "test.yaml:1: verbose: 'true' is not a boolean (true or false)");
  EXPECT_EQ(config_error("seed: 1\ngp:\n  noise: high\n"),
            "test.yaml:3: gp.noise: 'high' is not a finite number");
  EXPECT_EQ(config_error("gp:\n  noise: .inf\n"),
            "test.yaml:2: gp.noise: '.inf' is not a finite number");
  EXPECT_EQ(config_error("seed: [1, 2]\n"), "test.yaml:1: seed: expected a single int, got a list");
  EXPECT_EQ(config_error("name: {first: x}\n"),
            "test.yaml:1: name: expected a single string, got a mapping");
  EXPECT_EQ(config_error("grid:\n  sizes: [8, x]\n"),
            "test.yaml:2: grid.sizes: 'x' is not an integer");
  EXPECT_EQ(config_error("seed: 1\n", {"a.b=1.5"}), "--set: a.b: '1.5' is not an integer");
}

TEST(ParamsTest, OutOfRangeErrors) {
  EXPECT_EQ(config_error("seed: -1\n"), "test.yaml:1: seed: -1 is out of range >= 0");
  EXPECT_EQ(config_error("gp:\n  noise: 1.5\n"),
            "test.yaml:2: gp.noise: 1.5 is out of range [0, 1]");
  EXPECT_EQ(config_error("grid:\n  sizes: [32, 2048]\n"),
            "test.yaml:2: grid.sizes: 2048 is out of range [1, 1024]");
  EXPECT_EQ(config_error("grid:\n  scales: [-0.5]\n"),
            "test.yaml:2: grid.scales: -0.5 is out of range >= 0");
  EXPECT_EQ(config_error("seed: 1\n", {"gp.noise=2"}), "--set: gp.noise: 2 is out of range [0, 1]");
}

TEST(ParamsTest, NotOneOfTheChoicesErrors) {
  EXPECT_EQ(config_error("gp:\n  method: vi\n"),
            "test.yaml:2: gp.method: 'vi' is not one of laplace, ep");
  EXPECT_EQ(config_error("gp:\n  kernels: [SE, RQ]\n"),
            "test.yaml:2: gp.kernels: 'RQ' is not one of SE, NN, M32");
  EXPECT_EQ(config_error("seed: 1\n", {"gp.method=EP"}),
            "--set: gp.method: 'EP' is not one of laplace, ep; did you mean 'ep'?");
}

TEST(ParamsTest, EmptyListIsAnError) {
  EXPECT_EQ(config_error("gp:\n  kernels: []\n"),
            "test.yaml:2: gp.kernels: is an empty list; give at least one value");
}

// A list whose default is empty (empty: every file) takes [], as config.resolved.yaml writes it,
// so `tabletop report` and --resume read back a run that left it unset.
TEST(ParamsTest, EmptyListIsTheValueOfAListWhoseDefaultIsEmpty) {
  ParamSchema s;
  s.add_choice_list("only", {}, {}, "names to keep; empty: all");
  const auto read = [&](const std::string& yaml) {
    return resolve_params_text(s, yaml, "test.yaml", {});
  };
  EXPECT_TRUE(read("only: []\n").get_string_list("only").empty());
  EXPECT_EQ(read("only: [a]\n").get_string_list("only"), std::vector<std::string>{"a"});
  const std::string written = read("{}\n").to_yaml(s);
  EXPECT_NE(written.find("only: []"), std::string::npos) << written;
  EXPECT_TRUE(read(written).get_string_list("only").empty());
}

// A group whose keys are declared in two places (shape-context's patches.*, around
// shape_context.*) is written as one map where its first key is declared: written twice, the
// resolved config would not read back ("patches: is set twice").
TEST(ParamsTest, AGroupDeclaredInTwoPlacesIsWrittenOnce) {
  ParamSchema s;
  s.add_int("patches.count", 1, 0, 10, "a");
  s.add_int("context.bins", 2, 0, 10, "b");
  s.add_int("patches.size", 3, 0, 10, "c");
  s.add_int("seed", 4, 0, 10, "d");
  const auto read = [&](const std::string& yaml) {
    return resolve_params_text(s, yaml, "test.yaml", {});
  };
  const std::string written = read("patches:\n  size: 7\n").to_yaml(s);
  EXPECT_EQ(written, "patches:\n  count: 1\n  size: 7\ncontext:\n  bins: 2\nseed: 4\n");
  EXPECT_EQ(read(written).get_int("patches.size"), 7);
}

TEST(ParamsTest, DuplicateListElementIsAnError) {
  EXPECT_EQ(config_error("gp:\n  kernels: [SE, NN, SE]\n"),
            "test.yaml:2: gp.kernels: 'SE' is listed twice");
  EXPECT_EQ(config_error("grid:\n  sizes: [32, 32]\n"),
            "test.yaml:2: grid.sizes: '32' is listed twice");
}

TEST(ParamsTest, NullValueIsAnError) {
  EXPECT_EQ(config_error("seed: 1\nname:\n"), "test.yaml:2: name: has no value");
  EXPECT_EQ(config_error("gp:\n  noise: ~\n"), "test.yaml:2: gp.noise: has no value");
  EXPECT_EQ(config_error("seed: 1\n", {"name="}), "--set: name: has no value");
}

TEST(ParamsTest, SectionGivenAScalarIsAnError) {
  EXPECT_EQ(config_error("gp: 3\n"),
            "test.yaml:1: gp: is a section; expected a mapping of: method, kernels, noise, "
            "ep_sweeps");
  EXPECT_EQ(config_error("a:\n  c: 4\n"),
            "test.yaml:2: a.c: is a section; expected a mapping of: d");
}

// YAML would merge a repeated section or keep one of two documents silently.
TEST(ParamsTest, RepeatedSectionsSecondDocumentsAndSectionOverridesAreErrors) {
  EXPECT_EQ(config_error("gp:\n  noise: 0.2\nseed: 1\ngp:\n  method: ep\n"),
            "test.yaml:4: gp: is set twice");
  EXPECT_EQ(config_error("seed: 1\nseed: 2\n"), "test.yaml:2: seed: is set twice");
  EXPECT_EQ(config_error("seed: 1\n---\nseed: 2\n"),
            "test.yaml:2: a second YAML document ('---'); a config is one document");
  EXPECT_EQ(config_error("seed: 1\n...\nseed: 2\n"),
            "test.yaml:3: a second YAML document ('---'); a config is one document");
  EXPECT_EQ(config_error("---\nseed: 1\n# the end\n...\n", {"gp=5"}).rfind("--set: gp:", 0),
            0u);  // one document with its own markers is fine
  EXPECT_EQ(config_error("seed: 1\n", {"gp=5"}),
            "--set: gp: is a section; set one of its keys: method, kernels, noise, ep_sweeps");
}

TEST(ParamsTest, YamlSyntaxErrorNamesTheLine) {
  // "key: a: b" is the scanner's "illegal map value" at the second ':', on line 2.
  EXPECT_EQ(config_error("seed: 1\nname: a: b\n"),
            "test.yaml:2: YAML syntax error: illegal map value");
}

TEST(ParamsTest, EmptyOrNonMappingDocumentIsAnError) {
  EXPECT_EQ(config_error(""), "test.yaml: the config is empty");
  EXPECT_EQ(config_error("# only a comment\n"), "test.yaml: the config is empty");
  EXPECT_EQ(config_error("- 1\n- 2\n"), "test.yaml: the config must be a mapping of keys");
  // yaml-cpp 0.7's LoadAll looped forever (allocating) on these; found by tests/fuzz.
  EXPECT_EQ(config_error(","), "test.yaml: the config must be a mapping of keys");
  EXPECT_EQ(config_error(",tudy: y\n"), "test.yaml: the config must be a mapping of keys");
}

TEST(ParamsTest, MalformedOverrideIsAnError) {
  EXPECT_EQ(config_error("seed: 1\n", {"seed"}), "--set seed: expected key=value");
  EXPECT_EQ(config_error("seed: 1\n", {"=3"}), "--set =3: expected key=value");
  const std::string bad_yaml = config_error("seed: 1\n", {"name=[unclosed"});
  const std::string prefix = "--set: name: value is not valid YAML: ";
  EXPECT_EQ(bad_yaml.substr(0, prefix.size()), prefix) << bad_yaml;
}

TEST(ParamsTest, FailFormatsCrossKeyErrorsAtTheKeysOrigin) {
  const Params p = resolve("verbose: false\nseed: 4\n");
  try {
    p.fail("seed", "must be odd");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "test.yaml:2: seed: must be odd");
  }
}

TEST(ParamsTest, ConstraintDescribesRangeAndChoices) {
  const ParamSchema schema = test_schema();
  EXPECT_EQ(schema.find("seed")->constraint(), ">= 0");
  EXPECT_EQ(schema.find("gp.noise")->constraint(), "[0, 1]");
  EXPECT_EQ(schema.find("gp.method")->constraint(), "one of laplace, ep");
  EXPECT_EQ(schema.find("name")->constraint(), "");
  EXPECT_EQ(schema.find("gp.nothing"), nullptr);
}

TEST(ParamsTest, DeclaringAKeyTwiceIsALogicError) {
  ParamSchema schema = test_schema();
  EXPECT_THROW(schema.add_bool("seed", true, "again"), std::logic_error);
  const Params p = resolve("seed: 1\n");
  EXPECT_THROW(p.get_int("undeclared"), std::logic_error);
}

TEST(EditDistanceTest, KnownCases) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
  EXPECT_EQ(edit_distance("kernal", "kernels"), 2u);
  EXPECT_EQ(edit_distance("abc", "acb"), 2u);  // a transposition is two edits (not Damerau)
  // Case is ignored, so a mis-capitalised key is suggested.
  EXPECT_EQ(edit_distance("Kernels", "kernels"), 0u);
}

TEST(EditDistanceTest, IsAMetricOnRandomStrings) {
  Rng rng(2024);
  auto random_string = [&rng] {
    std::string s(rng.uniform_index(7), 'a');
    for (char& c : s) c = static_cast<char>('a' + rng.uniform_index(3));
    return s;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const std::string a = random_string(), b = random_string(), c = random_string();
    const std::size_t ab = edit_distance(a, b);
    EXPECT_EQ(ab, edit_distance(b, a)) << a << " " << b;
    EXPECT_EQ(ab == 0, a == b) << a << " " << b;
    EXPECT_LE(ab, std::max(a.size(), b.size())) << a << " " << b;
    EXPECT_GE(ab, a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
    EXPECT_LE(edit_distance(a, c), ab + edit_distance(b, c)) << a << " " << b << " " << c;
  }
}

}  // namespace
}  // namespace tabletop
