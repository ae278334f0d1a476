#include "tabletop/core/params.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tabletop/core/error.hpp"

namespace tabletop {
namespace {

std::string format_number(double v) {
  // Whole numbers print as integers (100000, not 1e+05): they are read by people.
  if (v == std::floor(v) && std::fabs(v) < 1e16) return std::to_string(static_cast<long long>(v));
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, end);
  return s;
}

template <class T>
std::string join(const std::vector<T>& items, const std::string& sep) {
  std::ostringstream out;
  for (std::size_t i = 0; i < items.size(); ++i) out << (i ? sep : "") << items[i];
  return out.str();
}

bool is_list(ParamType t) {
  return t == ParamType::kIntList || t == ParamType::kDoubleList || t == ParamType::kStringList;
}

// Location prefix of a YAML node: "file:line" (lines are 1-based for people).
std::string where(const std::string& source, const YAML::Mark& mark) {
  if (mark.line < 0) return source;
  return source + ":" + std::to_string(mark.line + 1);
}

[[noreturn]] void fail_at(const std::string& where, const std::string& key,
                          const std::string& problem) {
  throw ConfigError(where + ": " + key + ": " + problem);
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::optional<std::int64_t> parse_int(const std::string& s) {
  std::int64_t v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

std::optional<double> parse_double(const std::string& s) {
  if (s == ".inf" || s == "-.inf" || s == ".nan") return std::nullopt;  // never a valid setting
  double v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

void check_range(const ParamSpec& spec, double v, const std::string& shown,
                 const std::string& loc) {
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max))
    fail_at(loc, spec.key, shown + " is out of range " + spec.constraint());
}

void check_choice(const ParamSpec& spec, const std::string& v, const std::string& loc) {
  if (spec.choices.empty()) return;
  if (std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end())
    fail_at(
        loc, spec.key,
        quoted(v) + " is not one of " + join(spec.choices, ", ") + did_you_mean(v, spec.choices));
}

// Converts one scalar node to the element type; `loc` names where it was written.
ParamValue scalar_value(const ParamSpec& spec, ParamType elem, const YAML::Node& node,
                        const std::string& loc) {
  if (!node.IsScalar()) fail_at(loc, spec.key, "expected a scalar of type " + to_string(elem));
  const std::string& s = node.Scalar();
  const bool quoted_scalar = node.Tag() == "!";
  switch (elem) {
    case ParamType::kBool:
      if (!quoted_scalar && (s == "true" || s == "false")) return s == "true";
      fail_at(loc, spec.key, quoted(s) + " is not a boolean (true or false)");
    case ParamType::kInt: {
      auto v = quoted_scalar ? std::nullopt : parse_int(s);
      if (!v) fail_at(loc, spec.key, quoted(s) + " is not an integer");
      check_range(spec, static_cast<double>(*v), s, loc);
      return *v;
    }
    case ParamType::kDouble: {
      auto v = quoted_scalar ? std::nullopt : parse_double(s);
      if (!v) fail_at(loc, spec.key, quoted(s) + " is not a finite number");
      check_range(spec, *v, s, loc);
      return *v;
    }
    case ParamType::kString:
      if (!quoted_scalar && (s == "~" || s == "null" || s.empty()))
        fail_at(loc, spec.key, "has no value");
      check_choice(spec, s, loc);
      return s;
    default:
      break;
  }
  fail_at(loc, spec.key, "internal: bad element type");
}

ParamValue node_value(const ParamSpec& spec, const YAML::Node& node, const std::string& loc) {
  if (node.IsNull()) fail_at(loc, spec.key, "has no value");
  if (!is_list(spec.type)) {
    if (node.IsSequence() || node.IsMap())
      fail_at(loc, spec.key,
              "expected a single " + to_string(spec.type) + ", got a " +
                  (node.IsMap() ? "mapping" : "list"));
    return scalar_value(spec, spec.type, node, loc);
  }
  std::vector<YAML::Node> items;
  if (node.IsSequence()) {
    for (const auto& item : node) items.push_back(item);
  } else if (node.IsScalar()) {
    items.push_back(node);  // a single value stands for a one-element list
  } else {
    fail_at(loc, spec.key, "expected a " + to_string(spec.type) + ", got a mapping");
  }
  // [] is a value only of a list whose default is empty (e.g. recorded.files: every file), as
  // config.resolved.yaml writes it; elsewhere it is a slip.
  const bool empty_default = std::visit(
      [](const auto& v) {
        if constexpr (requires { v.empty(); } &&
                      !std::is_same_v<std::decay_t<decltype(v)>, std::string>)
          return v.empty();
        return false;
      },
      spec.default_value);
  if (items.empty()) {
    if (empty_default) return spec.default_value;
    fail_at(loc, spec.key, "is an empty list; give at least one value");
  }
  const ParamType elem = spec.type == ParamType::kIntList      ? ParamType::kInt
                         : spec.type == ParamType::kDoubleList ? ParamType::kDouble
                                                               : ParamType::kString;
  ParamValue out;
  std::set<std::string> seen;
  auto check_unique = [&](const std::string& shown) {
    if (spec.unique_elements && !seen.insert(shown).second)
      fail_at(loc, spec.key, quoted(shown) + " is listed twice");
  };
  if (elem == ParamType::kInt) {
    std::vector<std::int64_t> v;
    for (auto& n : items) {
      v.push_back(std::get<std::int64_t>(scalar_value(spec, elem, n, loc)));
      check_unique(std::to_string(v.back()));
    }
    out = v;
  } else if (elem == ParamType::kDouble) {
    std::vector<double> v;
    for (auto& n : items) {
      v.push_back(std::get<double>(scalar_value(spec, elem, n, loc)));
      check_unique(format_number(v.back()));
    }
    out = v;
  } else {
    std::vector<std::string> v;
    for (auto& n : items) {
      v.push_back(std::get<std::string>(scalar_value(spec, elem, n, loc)));
      check_unique(n.Scalar());
    }
    out = v;
  }
  return out;
}

// Keys of the schema directly under `prefix` ("" for the top level), for error messages.
std::vector<std::string> keys_under(const ParamSchema& schema, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& spec : schema.specs()) {
    if (spec.key.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = spec.key.substr(prefix.size());
    rest = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), rest) == out.end()) out.push_back(rest);
  }
  return out;
}

bool is_section(const ParamSchema& schema, const std::string& path) {
  const std::string p = path + ".";
  return std::any_of(schema.specs().begin(), schema.specs().end(),
                     [&](const ParamSpec& s) { return s.key.compare(0, p.size(), p) == 0; });
}

[[noreturn]] void unknown_key(const ParamSchema& schema, const std::string& loc,
                              const std::string& path) {
  const auto dot = path.rfind('.');
  std::string prefix = dot == std::string::npos ? "" : path.substr(0, dot + 1);
  std::string leaf = dot == std::string::npos ? path : path.substr(dot + 1);
  auto valid = keys_under(schema, prefix);
  while (valid.empty() && !prefix.empty()) {  // an unknown section: list its nearest known parent
    // (prefix "." - a key starting with a dot - has no parent but the top: found by tests/fuzz,
    // it had looped forever)
    const auto up = prefix.size() >= 2 ? prefix.rfind('.', prefix.size() - 2) : std::string::npos;
    leaf = path.substr(up == std::string::npos ? 0 : up + 1);
    leaf = leaf.substr(0, leaf.find('.'));
    prefix = up == std::string::npos ? "" : prefix.substr(0, up + 1);
    valid = keys_under(schema, prefix);
  }
  std::string best;
  std::size_t best_d = 3;  // suggest only close matches
  for (const auto& k : valid) {
    const std::size_t d = edit_distance(leaf, k);
    if (d < best_d) best_d = d, best = k;
  }
  std::string msg = "unknown key";
  if (!best.empty()) msg += "; did you mean '" + prefix + best + "'?";
  msg += " (valid keys" +
         (prefix.empty() ? std::string() : " under '" + prefix.substr(0, prefix.size() - 1) + "'") +
         ": " + join(valid, ", ") + ")";
  fail_at(loc, path, msg);
}

struct Setting {
  ParamValue value;
  std::string loc;
};

void walk(const ParamSchema& schema, const YAML::Node& map, const std::string& prefix,
          const std::string& source, std::map<std::string, Setting>& out) {
  std::set<std::string> seen;  // a key twice in one mapping (YAML would merge or override it)
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string loc = where(source, it->first.Mark());
    if (!it->first.IsScalar()) throw ConfigError(loc + ": keys must be plain names");
    const std::string path = prefix + it->first.Scalar();
    if (!seen.insert(path).second) fail_at(loc, path, "is set twice");
    if (const ParamSpec* spec = schema.find(path)) {
      if (out.count(path)) fail_at(loc, path, "is set twice");
      out[path] = Setting{node_value(*spec, it->second, loc), loc};
    } else if (is_section(schema, path)) {
      if (!it->second.IsMap())
        fail_at(
            loc, path,
            "is a section; expected a mapping of: " + join(keys_under(schema, path + "."), ", "));
      walk(schema, it->second, path + ".", source, out);
    } else {
      unknown_key(schema, loc, path);
    }
  }
}

// What the text holds besides YAML's own parse: the line (1-based) of a second document - a
// marker ("---" or "...") at the start of a line after the first content line - or 0, and
// whether any line is content (not blank, a comment or a marker). (yaml-cpp 0.7's LoadAll, which
// would tell the documents apart, loops forever and without bound in memory on inputs such as
// "," - yaml-cpp #1040.)
struct TextScan {
  int second_document = 0;
  bool content = false;
};

TextScan scan_text(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  TextScan scan;
  bool ended = false;
  for (int number = 1; std::getline(in, line); ++number) {
    const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    const auto first = line.find_first_not_of(" \t\r");
    const bool blank = first == std::string::npos || line[first] == '#';
    if (marker && scan.content) {
      if (line[0] == '-') return {number, true};  // "---" after content: a new document
      ended = true;  // "...": the end of the first; content after it is a second one
      continue;
    }
    if (!marker && !blank) {
      if (ended) return {number, true};
      scan.content = true;
    }
  }
  return scan;
}

YAML::Node load_yaml(const std::string& text, const std::string& source) {
  try {
    const TextScan scan = scan_text(text);
    if (scan.second_document)
      throw ConfigError(source + ":" + std::to_string(scan.second_document) +
                        ": a second YAML document ('---'); a config is one document");
    const YAML::Node root = YAML::Load(text);
    if (root.IsNull())
      throw ConfigError(source + (scan.content ? ": the config must be a mapping of keys"
                                               : ": the config is empty"));
    if (!root.IsMap()) throw ConfigError(source + ": the config must be a mapping of keys");
    return root;
  } catch (const YAML::Exception& e) {
    throw ConfigError(where(source, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

// A config is a regular file of at most 16 MiB: a device (/dev/zero) or a FIFO would be read
// until memory runs out or block.
std::string read_text(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw ConfigError(file.string() + ": no such config file");
  if (!std::filesystem::is_regular_file(file, ec))
    throw ConfigError(file.string() + ": not a regular file (a config must be a YAML file)");
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxBytes)
    throw ConfigError(file.string() + ": " + std::to_string(bytes) +
                      " bytes; a config file has at most 16 MiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot read the config file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Params resolve_root(const ParamSchema& schema, const YAML::Node& root, const std::string& source,
                    const std::vector<std::string>& overrides) {
  std::map<std::string, Setting> settings;
  walk(schema, root, "", source, settings);
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set " + ov + ": expected key=value");
    const std::string key = ov.substr(0, eq);
    const ParamSpec* spec = schema.find(key);
    if (!spec && is_section(schema, key))
      fail_at("--set", key,
              "is a section; set one of its keys: " + join(keys_under(schema, key + "."), ", "));
    if (!spec) unknown_key(schema, "--set", key);
    YAML::Node node;
    try {
      node = YAML::Load(ov.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      fail_at("--set", key, "value is not valid YAML: " + e.msg);
    }
    settings[key] = Setting{node_value(*spec, node, "--set"), "--set"};
  }
  Params params;
  for (const auto& spec : schema.specs()) {
    auto it = settings.find(spec.key);
    if (it != settings.end())
      params.set(spec.key, it->second.value, it->second.loc);
    else
      params.set(spec.key, spec.default_value, "default");
  }
  for (const auto& spec : schema.specs()) {
    if (spec.active_if_key.empty() || !params.was_set(spec.key)) continue;
    const std::string actual = format_value(params.value(spec.active_if_key));
    if (actual != spec.active_if_value)
      fail_at(params.origin(spec.key), spec.key,
              "is set but unused: it applies only when " + spec.active_if_key + " is '" +
                  spec.active_if_value + "', and " + spec.active_if_key + " is '" + actual + "'");
  }
  return params;
}

void emit(YAML::Emitter& out, const ParamValue& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) {
          out << YAML::Value << format_number(x);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          out << YAML::Flow << YAML::BeginSeq;
          for (double d : x) out << format_number(d);
          out << YAML::EndSeq;
        } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>> ||
                             std::is_same_v<T, std::vector<std::string>>) {
          out << YAML::Flow << YAML::BeginSeq;
          for (const auto& e : x) out << e;
          out << YAML::EndSeq;
        } else {
          out << x;
        }
      },
      v);
}

}  // namespace

std::string to_string(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "float";
    case ParamType::kString:
      return "string";
    case ParamType::kIntList:
      return "list of int";
    case ParamType::kDoubleList:
      return "list of float";
    case ParamType::kStringList:
      return "list of string";
  }
  return "?";
}

std::string format_value(const ParamValue& value) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>)
          return std::to_string(x);
        else if constexpr (std::is_same_v<T, double>)
          return format_number(x);
        else if constexpr (std::is_same_v<T, std::string>)
          return x;
        else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::vector<std::string> s;
          for (double d : x) s.push_back(format_number(d));
          return "[" + join(s, ", ") + "]";
        } else {
          return "[" + join(x, ", ") + "]";
        }
      },
      value);
}

std::string ParamSpec::constraint() const {
  if (!choices.empty()) return "one of " + join(choices, ", ");
  if (min && max) return "[" + format_number(*min) + ", " + format_number(*max) + "]";
  if (min) return ">= " + format_number(*min);
  if (max) return "<= " + format_number(*max);
  return "";
}

ParamSpec& ParamSchema::add(ParamSpec spec) {
  if (find(spec.key)) throw std::logic_error("parameter declared twice: " + spec.key);
  specs_.push_back(std::move(spec));
  return specs_.back();
}

ParamSchema& ParamSchema::add_bool(const std::string& key, bool def, const std::string& doc) {
  add({key, ParamType::kBool, doc, def});
  return *this;
}
ParamSchema& ParamSchema::add_int(const std::string& key, std::int64_t def,
                                  std::optional<double> min, std::optional<double> max,
                                  const std::string& doc) {
  add({key, ParamType::kInt, doc, def, min, max});
  return *this;
}
ParamSchema& ParamSchema::add_double(const std::string& key, double def, std::optional<double> min,
                                     std::optional<double> max, const std::string& doc) {
  add({key, ParamType::kDouble, doc, def, min, max});
  return *this;
}
ParamSchema& ParamSchema::add_string(const std::string& key, const std::string& def,
                                     const std::string& doc) {
  add({key, ParamType::kString, doc, def});
  return *this;
}
ParamSchema& ParamSchema::add_choice(const std::string& key, const std::string& def,
                                     std::vector<std::string> choices, const std::string& doc) {
  add({key, ParamType::kString, doc, def, {}, {}, std::move(choices)});
  return *this;
}
ParamSchema& ParamSchema::add_int_list(const std::string& key, std::vector<std::int64_t> def,
                                       std::optional<double> min, std::optional<double> max,
                                       const std::string& doc) {
  add({key, ParamType::kIntList, doc, std::move(def), min, max, {}, true});
  return *this;
}
ParamSchema& ParamSchema::add_double_list(const std::string& key, std::vector<double> def,
                                          std::optional<double> min, std::optional<double> max,
                                          const std::string& doc) {
  add({key, ParamType::kDoubleList, doc, std::move(def), min, max, {}, true});
  return *this;
}
ParamSchema& ParamSchema::add_choice_list(const std::string& key, std::vector<std::string> def,
                                          std::vector<std::string> choices,
                                          const std::string& doc) {
  add({key, ParamType::kStringList, doc, std::move(def), {}, {}, std::move(choices), true});
  return *this;
}
ParamSchema& ParamSchema::append(const ParamSpec& spec) {
  add(spec);
  return *this;
}
ParamSchema& ParamSchema::only_if(const std::string& key, const std::string& value) {
  specs_.back().active_if_key = key;
  specs_.back().active_if_value = value;
  return *this;
}

const ParamSpec* ParamSchema::find(const std::string& key) const {
  for (const auto& s : specs_)
    if (s.key == key) return &s;
  return nullptr;
}

void Params::set(const std::string& key, ParamValue value, std::string origin) {
  values_[key] = std::move(value);
  origins_[key] = std::move(origin);
}

const ParamValue& Params::at(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("parameter not declared: " + key);
  return it->second;
}

const ParamValue& Params::value(const std::string& key) const { return at(key); }
bool Params::get_bool(const std::string& key) const { return std::get<bool>(at(key)); }
std::int64_t Params::get_int(const std::string& key) const {
  return std::get<std::int64_t>(at(key));
}
double Params::get_double(const std::string& key) const { return std::get<double>(at(key)); }
const std::string& Params::get_string(const std::string& key) const {
  return std::get<std::string>(at(key));
}
const std::vector<std::int64_t>& Params::get_int_list(const std::string& key) const {
  return std::get<std::vector<std::int64_t>>(at(key));
}
const std::vector<double>& Params::get_double_list(const std::string& key) const {
  return std::get<std::vector<double>>(at(key));
}
const std::vector<std::string>& Params::get_string_list(const std::string& key) const {
  return std::get<std::vector<std::string>>(at(key));
}
const std::string& Params::origin(const std::string& key) const {
  at(key);
  return origins_.at(key);
}
bool Params::was_set(const std::string& key) const { return origin(key) != "default"; }

void Params::fail(const std::string& key, const std::string& problem) const {
  fail_at(origin(key), key, problem);
}

std::string Params::to_yaml(const ParamSchema& schema) const {
  // Keys in declaration order, except that a group's keys are emitted together where its first
  // key is declared (a group declared in two places must not become two maps of one name):
  // each key sorts by the declaration index of the first key of each of its enclosing groups.
  std::map<std::string, std::size_t> first;  // group path (and key) -> first declaration index
  std::vector<std::pair<std::vector<std::size_t>, const ParamSpec*>> ordered;
  for (const auto& spec : schema.specs()) {
    std::vector<std::size_t> rank;
    for (std::size_t dot = 0;; ++dot) {
      dot = spec.key.find('.', dot);
      const std::string prefix = spec.key.substr(0, dot);
      rank.push_back(first.emplace(prefix, first.size()).first->second);
      if (dot == std::string::npos) break;
    }
    ordered.emplace_back(std::move(rank), &spec);
  }
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::vector<std::string> open;  // currently open section path components
  for (const auto& [rank, spec_ptr] : ordered) {
    const ParamSpec& spec = *spec_ptr;
    // A key that does not apply (its only_if condition is false) is left out, so the resolved
    // config reads back under the same strict rules.
    if (!spec.active_if_key.empty() && format_value(at(spec.active_if_key)) != spec.active_if_value)
      continue;
    std::vector<std::string> parts;
    std::stringstream ss(spec.key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common])
      ++common;
    while (open.size() > common) {
      out << YAML::EndMap;
      open.pop_back();
    }
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[i]);
    }
    out << YAML::Key << parts.back() << YAML::Value;
    emit(out, at(spec.key));
  }
  while (!open.empty()) {
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string read_config_study(const std::filesystem::path& file) {
  const std::string source = file.string();
  YAML::Node root = load_yaml(read_text(file), source);
  const YAML::Node study = root["study"];
  if (!study) throw ConfigError(source + ": study: missing; every config names its study");
  if (!study.IsScalar())
    throw ConfigError(where(source, study.Mark()) + ": study: expected a name");
  return study.Scalar();
}

namespace {

void collect_leaves(const YAML::Node& node, const std::string& prefix,
                    std::map<std::string, std::string>& out) {
  if (node.IsMap() && node.size() > 0) {
    for (const auto& kv : node)
      collect_leaves(kv.second, prefix + (prefix.empty() ? "" : ".") + kv.first.as<std::string>(),
                     out);
    return;
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  out[prefix] = e.c_str();
}

}  // namespace

std::map<std::string, std::string> config_leaves(const std::filesystem::path& file) {
  std::map<std::string, std::string> leaves;
  try {
    collect_leaves(load_yaml(read_text(file), file.string()), "", leaves);
  } catch (const YAML::Exception& e) {
    throw ConfigError(where(file.string(), e.mark) + ": " + e.msg);
  }
  return leaves;
}

Params resolve_params(const ParamSchema& schema, const std::filesystem::path& file,
                      const std::vector<std::string>& overrides) {
  return resolve_params_text(schema, read_text(file), file.string(), overrides);
}

Params resolve_params_text(const ParamSchema& schema, const std::string& yaml_text,
                           const std::string& source_name,
                           const std::vector<std::string>& overrides) {
  return resolve_root(schema, load_yaml(yaml_text, source_name), source_name, overrides);
}

namespace {

// Edit distance with letter case ignored; with `swaps`, a swap of two neighbours costs one edit
// (optimal string alignment) instead of two.
std::size_t distance(const std::string& a, const std::string& b, bool swaps) {
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (swaps && i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  return distance(a, b, false);
}

std::string closest_name(const std::string& name, const std::vector<std::string>& names) {
  // Letter case aside, and a swap of two neighbours costing one edit: 'probti' is one edit from
  // 'probit', 'EP' none from 'ep'; 'median' (two from 'mean') and 'prm_u4' (only its digit
  // differs from 'prm_u1') are not suggested.
  auto letters = [](std::string t) {
    std::erase_if(t, [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; });
    return t;
  };
  std::string best;
  std::size_t best_d = std::max<std::size_t>(1, name.size() / 4) + 1;
  for (const auto& candidate : names) {
    // Names apart only in their digits are variants (prm_u4, prm_u1), not typos of each other.
    if (distance(name, candidate, false) > 0 &&
        distance(letters(name), letters(candidate), false) == 0)
      continue;
    const std::size_t d = distance(name, candidate, true);
    if (d < best_d) best_d = d, best = candidate;
  }
  return best;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& names) {
  const std::string best = closest_name(name, names);
  return best.empty() || best == name ? "" : "; did you mean '" + best + "'?";
}

}  // namespace tabletop
