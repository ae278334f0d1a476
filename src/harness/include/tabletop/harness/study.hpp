#pragma once
// The study interface: every study declares its parameters, splits its work into independent
// trials, and derives its tables and figures from the trial tables alone. This is all the
// harness knows of a study; studies are written against `typed_study.hpp`, which binds the
// parameters to a typed options struct.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tabletop/core/params.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/harness/labels.hpp"

namespace tabletop::harness {

/// An outside method scored by `tabletop score`: its name in the tables and the folder of its
/// prediction files, one subfolder per export unit (checked before any trial runs).
struct ExternalMethod {
  std::string name;
  std::filesystem::path predictions;  // scored from files (`score --predictions`)
  // or an interactive study's agent (`score --agent`): a command each trial starts and asks
  // (harness/agent_process.hpp), each answer within agent_timeout_s
  std::string agent;
  double agent_timeout_s = 60;
};

/// What a study may know about the run it is part of.
struct RunEnv {
  std::uint64_t seed = 1;
  std::filesystem::path data_root;         // empty when no data root exists
  std::optional<ExternalMethod> external;  // `tabletop score`: one more method, from files
};

/// One input an outside method predicts from (`tabletop export`): its folder under units/ and
/// the trial key cells it stands for (e.g. scene 3 at camera height 0.6).
struct ExportUnit {
  std::string id;
  std::vector<std::pair<std::string, Cell>> key;
};

/// The files of one unit: relative path -> content.
using UnitFiles = std::map<std::string, std::string>;

/// The output of one trial. `results` are the trial's result columns (status and error are added
/// by the harness); `curves` and `timings` rows follow the plan's curve and timing columns.
struct TrialOutput {
  std::vector<Cell> results;
  // A trial that evaluates several methods on the same data returns one row per method here
  // instead: each row is the plan's inner key cells followed by its result cells. Every row
  // shares the trial's status and error, unless `row_status` gives it its own.
  std::vector<std::vector<Cell>> rows;
  // Per row of `rows` (empty: none): that row's status and error, for a method that failed
  // where the others of the same trial succeeded. A row's "ok" never hides a failed trial: a
  // trial whose status is not ok gives every row its status.
  std::vector<std::pair<std::string, std::string>> row_status;
  std::vector<std::vector<Cell>> curves;
  std::vector<Cell> timings;
  std::vector<std::vector<Cell>> timing_rows;  // several timing rows (e.g. one per method)
  std::string status = "ok";  // "ok", or a short word for a recorded algorithm outcome
  std::string error;          // why, when status is not ok
  std::map<std::string, std::string> artifacts;  // extra files: relative path -> content
};

/// What one trial of a plan needs at its peak, as far as the plan can tell beforehand.
struct MemoryEstimate {
  double bytes = 0;   // per trial
  std::string key;    // the config key that drives it (named when the run is refused)
  std::string basis;  // how it is computed, for the log
};

/// The trials of one run, fixed by the resolved parameters.
class StudyPlan {
 public:
  virtual ~StudyPlan() = default;
  virtual std::size_t num_trials() const = 0;
  /// Columns identifying a trial (scene, method, setting) and their values for trial i.
  virtual std::vector<std::string> key_columns() const = 0;
  virtual std::vector<Cell> trial_key(std::size_t i) const = 0;
  /// Columns that tell apart the rows of one trial (e.g. "method"), after the key columns.
  virtual std::vector<std::string> inner_key_columns() const { return {}; }
  virtual std::vector<std::string> result_columns() const = 0;
  virtual std::vector<std::string> curve_columns() const { return {}; }
  virtual std::vector<std::string> timing_columns() const { return {}; }
  /// Runs trial i. It must depend only on the parameters, the seed and i (not on other trials,
  /// threads or time), and may throw: the harness records the error and goes on.
  virtual TrialOutput run_trial(std::size_t i) const = 0;
  /// Whether trials may run on threads of one process. A plan whose trials call a library with
  /// process-wide mutable state (PCL's Poisson) says no: its trials then run in worker
  /// processes (see --jobs), and a crash inside one costs only that trial.
  virtual bool thread_safe() const { return true; }
  /// The peak memory of one trial, for plans whose cost is predictable (the run is refused
  /// before any trial when jobs x this exceeds the machine's memory); none by default.
  virtual std::optional<MemoryEstimate> memory_estimate() const { return std::nullopt; }
  /// Trial i's number in its run, for log lines (a shard's plan holds only some of the run's).
  virtual std::size_t trial_number(std::size_t i) const { return i; }

  // ---- outside methods (`tabletop export` and `tabletop score`; docs/external-methods.md)
  /// The inputs an outside method works from, one unit per distinct input; empty: this study
  /// (or this source) cannot be exported yet.
  virtual std::vector<ExportUnit> export_units() const { return {}; }
  /// What a method may see of unit u, as files: never the ground truth.
  virtual UnitFiles export_files(std::size_t) const { return {}; }
  /// What every unit shares (a model database), as files under the bundle's shared/; none by
  /// default.
  virtual UnitFiles shared_files() const { return {}; }
  /// A built-in method's predictions of unit u in the format `score` reads (`export
  /// --predictions-of`); ConfigError when the study has no such method.
  virtual UnitFiles method_predictions(std::size_t, const std::string&) const { return {}; }
  /// Reads and checks an outside method's files of unit u in `dir` (DataError naming the file:
  /// missing, mis-sized, not finite, not parseable); returns the file names it read.
  virtual std::vector<std::string> check_predictions(std::size_t,
                                                     const std::filesystem::path&) const {
    return {};
  }
  /// Whether the study's methods act on what their last action found (haptic exploration): an
  /// outside method then is an agent (`score --agent CMD`), asked by each trial, not files.
  virtual bool interactive() const { return false; }
  /// `tabletop agent`: answers the study's agent requests (one JSON line each on `in`) with the
  /// built-in method `method`, as an outside agent would, until `in` ends. ConfigError when the
  /// study is not interactive or has no such method.
  virtual void serve_agent(const std::string& method, std::istream& in, std::ostream& out) const;
};

/// The per-trial tables a run wrote, as read back by `tabletop report`.
struct TrialTables {
  Table trials, curves, timings;
  // The run directory with the trials' artifacts (TrialOutput::artifacts) already in it; empty
  // when there is none (an aggregation then leaves out what it would read from them).
  std::filesystem::path dir;
  // The run's master seed, for an aggregation that draws at random (segment-entropy's detection
  // splits): it derives its generators from this, as a trial does from RunEnv::seed.
  std::uint64_t seed = 1;
};

struct ReportTable {
  std::string name;     // file stem under tables/ (or timing/ when !deterministic)
  std::string caption;  // one sentence: what the numbers are
  Table table;
  bool deterministic = true;  // false for wall-clock timings: excluded from `compare`
};

struct ReportFigure {
  std::string name;  // file stem under figures/
  std::string caption;
  std::string spec_json;  // one figure object of scripts/plot.py's figures.json
};

struct Aggregation {
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  std::string notes_markdown;  // what was measured, and how to read it
  // The table a paper would show first: printed at the end of `tabletop run` (its name; empty:
  // the first deterministic table).
  std::string headline;
  // The study's label table: its table names (report headings), column names (table headers,
  // figure axes) and key values (legends) as a person reads them; others read by
  // generic_label.
  Labels labels;
};

/// The metric `tabletop compare --summary` sets side by side: a trials.csv column, the key
/// columns that name a method (the summary's rows; the other key columns name what the methods
/// ran on, and pair the runs for the paired test), and which way is better.
struct HeadlineMetric {
  std::string metric;
  std::vector<std::string> methods;
  bool higher_is_better = true;
};

class Study {
 public:
  virtual ~Study() = default;
  virtual std::string name() const = 0;   // e.g. "occupancy-kernels"
  virtual std::string title() const = 0;  // one line
  /// The study's own parameters (the harness adds `study` and `seed`).
  virtual ParamSchema schema() const = 0;
  /// Cross-key checks beyond each key's own range; throw via Params::fail.
  virtual void validate(const Params& params) const {}
  /// Prepares the trials (may read recorded data: bad data is a DataError here, before any
  /// result is written).
  virtual std::unique_ptr<StudyPlan> plan(const Params& params, const RunEnv& env) const = 0;
  virtual Aggregation aggregate(const Params& params, const TrialTables& tables) const = 0;
  /// The headline metric for `compare --summary`; none by default.
  virtual std::optional<HeadlineMetric> headline_metric(const Params& params) const {
    return std::nullopt;
  }
};

}  // namespace tabletop::harness
