#pragma once
// Declared parameters: each key is declared once (type, default, range or choices, one-line doc).
// The declaration drives strict YAML parsing, validation, `tabletop describe` and the resolved
// config saved with every run (after libpointmatcher's and OMPL's declareParam).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace tabletop {

enum class ParamType { kBool, kInt, kDouble, kString, kIntList, kDoubleList, kStringList };

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::int64_t>,
                                std::vector<double>, std::vector<std::string>>;

std::string to_string(ParamType type);
/// Human-readable rendering of a value, as it would be written in YAML flow style.
std::string format_value(const ParamValue& value);

struct ParamSpec {
  std::string key;  // dotted path, e.g. "gp.kernels"
  ParamType type = ParamType::kString;
  std::string doc;
  ParamValue default_value;
  std::optional<double> min, max;    // numbers, and each element of numeric lists (inclusive)
  std::vector<std::string> choices;  // strings, and each element of string lists
  bool unique_elements = false;      // lists: no repeated element
  // The key only applies when `active_if_key` has the value `active_if_value`; setting it
  // otherwise is the "set but unused" error.
  std::string active_if_key, active_if_value;

  std::string constraint() const;  // "[1, 100]", "one of a, b", "" when unconstrained
};

class ParamSchema {
 public:
  ParamSchema& add_bool(const std::string& key, bool def, const std::string& doc);
  ParamSchema& add_int(const std::string& key, std::int64_t def, std::optional<double> min,
                       std::optional<double> max, const std::string& doc);
  ParamSchema& add_double(const std::string& key, double def, std::optional<double> min,
                          std::optional<double> max, const std::string& doc);
  ParamSchema& add_string(const std::string& key, const std::string& def, const std::string& doc);
  ParamSchema& add_choice(const std::string& key, const std::string& def,
                          std::vector<std::string> choices, const std::string& doc);
  ParamSchema& add_int_list(const std::string& key, std::vector<std::int64_t> def,
                            std::optional<double> min, std::optional<double> max,
                            const std::string& doc);
  ParamSchema& add_double_list(const std::string& key, std::vector<double> def,
                               std::optional<double> min, std::optional<double> max,
                               const std::string& doc);
  ParamSchema& add_choice_list(const std::string& key, std::vector<std::string> def,
                               std::vector<std::string> choices, const std::string& doc);
  /// Adds an already-built declaration (merging schemas); duplicate keys are a logic error.
  ParamSchema& append(const ParamSpec& spec);
  /// Marks the most recently added key as applying only when `key` == `value`.
  ParamSchema& only_if(const std::string& key, const std::string& value);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& key) const;

 private:
  ParamSpec& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

/// Resolved parameter values (every declared key, defaults included) with their origins.
class Params {
 public:
  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  const std::vector<std::int64_t>& get_int_list(const std::string& key) const;
  const std::vector<double>& get_double_list(const std::string& key) const;
  const std::vector<std::string>& get_string_list(const std::string& key) const;
  const ParamValue& value(const std::string& key) const;
  /// Whether the key is declared (and so resolved) at all.
  bool has(const std::string& key) const { return values_.count(key) > 0; }

  /// "file:line" of the key's setting, "--set" for overrides, "default" otherwise.
  const std::string& origin(const std::string& key) const;
  bool was_set(const std::string& key) const;
  /// A ConfigError for a cross-key constraint, formatted like the parser's own errors.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  /// The resolved config as YAML, in declaration order, nested by the dotted keys; keys that do
  /// not apply under this config's settings (only_if) are left out.
  std::string to_yaml(const ParamSchema& schema) const;

  void set(const std::string& key, ParamValue value, std::string origin);

 private:
  const ParamValue& at(const std::string& key) const;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, std::string> origins_;
};

/// Reads the top-level `study:` key of a config file (ConfigError when missing).
std::string read_config_study(const std::filesystem::path& file);

/// Every leaf of a config file as "key.path" -> its YAML text (a sequence in flow style,
/// "[SE, NN]"), without resolving it against a schema: to show how two runs' configs differ
/// even when the build reading them no longer knows some key. ConfigError as for a config.
std::map<std::string, std::string> config_leaves(const std::filesystem::path& file);

/// Strict resolution: file values, then `key=value` overrides, then defaults; then checks
/// "set but unused" keys. Every problem is a ConfigError "file:line: key: problem".
Params resolve_params(const ParamSchema& schema, const std::filesystem::path& file,
                      const std::vector<std::string>& overrides);

/// Resolution from YAML text (tests, and configs built in memory); `source_name` names it.
Params resolve_params_text(const ParamSchema& schema, const std::string& yaml_text,
                           const std::string& source_name,
                           const std::vector<std::string>& overrides);

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The name of `names` closest to `name`, ignoring letter case and counting a swap of neighbours
/// as one edit, within max(1, length / 4) edits (the first of equals); empty when none is that
/// close.
std::string closest_name(const std::string& name, const std::vector<std::string>& names);
/// "; did you mean 'x'?" for closest_name's x, or empty.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& names);

}  // namespace tabletop
