// Parameter sweeps: `tabletop run CONFIG --sweep key=v1,v2 [--sweep key2=...]` runs the
// cartesian product of the values as separate runs of one sweep folder,
// <out>/<study>/<sweep name>/, with index.csv naming each run and its values.
#include <cctype>
#include <iostream>
#include <set>

#include "run_steps.hpp"

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/core/table.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {
namespace {

// Splits at the commas that are outside brackets, braces and quotes, so that YAML values such
// as [SE, NN] stay whole.
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  for (std::string& v : out) {
    const auto a = v.find_first_not_of(' '), b = v.find_last_not_of(' ');
    v = a == std::string::npos ? "" : v.substr(a, b - a + 1);
  }
  return out;
}

// A value as part of a directory name: letters, digits, '.', '-' and '_' kept, brackets,
// braces, quotes and spaces dropped, the rest '_' ("[SE, NN]" -> "SE_NN").
std::string name_part(const std::string& value) {
  std::string s;
  for (char c : value) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')
      s += c;
    else if (std::string("[]{}\"' ").find(c) == std::string::npos)
      s += '_';
  }
  return s;
}

// The key an override sets ("a.b=1" -> "a.b").
std::string override_key(const std::string& o) { return o.substr(0, o.find('=')); }

}  // namespace

std::vector<SweepAxis> parse_sweeps(const std::vector<std::string>& specs,
                                    const std::vector<std::string>& overrides) {
  std::vector<SweepAxis> axes;
  std::set<std::string> keys;
  for (const std::string& spec : specs) {
    const auto eq = spec.find('=');
    SweepAxis a;
    a.key = eq == std::string::npos ? "" : spec.substr(0, eq);
    if (a.key.empty() || a.key.find(' ') != std::string::npos)
      throw ConfigError("--sweep '" + spec + "': must be key=v1,v2,... (e.g. seed=1,2,3)");
    a.values = split_values(spec.substr(eq + 1));
    for (const std::string& v : a.values)
      if (v.empty())
        throw ConfigError("--sweep '" + spec + "': an empty value (values are separated by ',')");
    if (!keys.insert(a.key).second)
      throw ConfigError("--sweep " + a.key + ": swept twice (give all its values in one --sweep)");
    for (const std::string& o : overrides)
      if (override_key(o) == a.key)
        throw ConfigError("--sweep " + a.key + ": also set by --set " + o);
    std::set<std::string> seen;
    for (const std::string& v : a.values)
      if (!seen.insert(v).second) throw ConfigError("--sweep " + a.key + ": '" + v + "' twice");
    axes.push_back(std::move(a));
  }
  return axes;
}

std::vector<SweepRun> expand_sweep(const std::vector<SweepAxis>& axes) {
  std::vector<SweepRun> runs{SweepRun{}};
  for (const SweepAxis& a : axes) {
    std::vector<SweepRun> next;
    for (const SweepRun& r : runs)
      for (const std::string& v : a.values) {
        SweepRun x = r;
        x.name += (x.name.empty() ? "" : "+") + a.key + "=" + name_part(v);
        x.overrides.push_back(a.key + "=" + v);
        x.values.push_back(v);
        next.push_back(std::move(x));
      }
    runs = std::move(next);
  }
  std::set<std::string> names;
  for (const SweepRun& r : runs)
    if (!names.insert(r.name).second)
      throw ConfigError("--sweep: two runs would both be named '" + r.name +
                        "' (values that differ only in characters other than letters, digits, "
                        "'.', '-' and '_')");
  return runs;
}

namespace detail {

SweepPlan plan_sweep(const Registry& registry, const RunRequest& req) {
  SweepPlan plan;
  plan.axes = parse_sweeps(req.sweeps, req.overrides);
  plan.runs = expand_sweep(plan.axes);
  // Every run's config must resolve before the first one starts.
  const Study* study = nullptr;
  for (const SweepRun& r : plan.runs) {
    std::vector<std::string> overrides = req.overrides;
    overrides.insert(overrides.end(), r.overrides.begin(), r.overrides.end());
    try {
      study = resolve_config(registry, req.config, overrides).study;
    } catch (const ConfigError& e) {
      std::string what = e.what();
      for (const SweepAxis& a : plan.axes)  // name the sweep, not --set, for a swept key
        if (what.rfind("--set: " + a.key + ":", 0) == 0) what = "--sweep: " + what.substr(7);
      throw ConfigError(what + " (in sweep run " + r.name + ")");
    }
  }
  plan.name = run_name(req.name, req.config.stem().string() + "-sweep");
  plan.study = study->name();
  plan.dir = req.out_dir / plan.study / plan.name;
  return plan;
}

std::string sweep_index_csv(const SweepPlan& plan) {
  std::vector<std::string> cols{"run"};
  for (const SweepAxis& a : plan.axes) cols.push_back(a.key);
  Table t(cols);
  for (const SweepRun& r : plan.runs) {
    std::vector<Cell> row{r.name};
    row.insert(row.end(), r.values.begin(), r.values.end());
    t.add_row(std::move(row));
  }
  return t.to_csv();
}

}  // namespace detail

fs::path run_sweep(const Registry& registry, const RunRequest& req) {
  const detail::SweepPlan plan = detail::plan_sweep(registry, req);
  // The directory each run (or its shard) commits, and whether it is there already.
  auto done_dir = [&](const SweepRun& r) {
    return plan.dir / (req.shard.any() ? detail::shard_dir_name(r.name, req.shard) : r.name);
  };
  if (!req.force && !req.resume)
    for (const SweepRun& r : plan.runs)
      if (fs::exists(done_dir(r)))
        throw IoError(done_dir(r).string() +
                      ": a run of this sweep exists; pass --resume to run only the missing ones "
                      "or --force to run all again");
  const std::string index = detail::sweep_index_csv(plan);
  const fs::path index_file = plan.dir / "index.csv";
  if (fs::exists(index_file) && read_file(index_file) != index && !req.force)
    throw IoError(index_file.string() +
                  ": the index of another sweep (other keys or values); choose another --name "
                  "or pass --force");
  std::error_code ec;
  fs::create_directories(plan.dir, ec);
  if (ec) throw IoError(plan.dir.string() + ": cannot create the sweep folder: " + ec.message());
  write_file_atomic(index_file, index);
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const SweepRun& r = plan.runs[k];
    const std::string which = "sweep " + plan.name + ", run " + std::to_string(k + 1) + " of " +
                              std::to_string(plan.runs.size()) + ": " + r.name;
    if (req.resume && !req.force && fs::exists(done_dir(r))) {
      if (!req.quiet) std::cerr << "tabletop: " << which << ": done earlier\n";
      continue;
    }
    if (!req.quiet) std::cerr << "tabletop: " << which << "\n";
    RunRequest one = req;
    one.sweeps.clear();
    one.overrides.insert(one.overrides.end(), r.overrides.begin(), r.overrides.end());
    one.root_dir = plan.dir;
    one.name = r.name;
    run_config(registry, one);
  }
  return plan.dir;
}

}  // namespace tabletop::harness
