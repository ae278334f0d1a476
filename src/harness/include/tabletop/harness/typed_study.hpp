#pragma once
// How a study is written: typed options (an OptionSchema), a plan over a TrialGrid whose rows
// are set by column name, and an aggregation from the trial tables; `make_study` turns the four
// into the Study the harness runs. src/studies/example/ is the smallest complete one.
#include <memory>
#include <string>
#include <vector>

#include "tabletop/core/options.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/core/trial_grid.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness {

/// A study in terms of its options struct O, parsed once from the resolved parameters.
template <class O>
struct StudyDefinition {
  std::string name;   // e.g. "height-maps": the config's `study`, results/<name>/
  std::string title;  // one line
  /// The option declarations (keys, docs, ranges, the fields they fill).
  const OptionSchema<O>& (*options)();
  /// Cross-key checks beyond each key's own range; report through Params::fail (optional).
  void (*check)(const O& options, const Params& params) = nullptr;
  /// The trials; may read recorded data (bad data is a DataError, or Params::fail naming the
  /// key, before any result is written).
  std::unique_ptr<StudyPlan> (*plan)(const O& options, const Params& params, const RunEnv& env);
  /// Tables and figures from the trial tables alone.
  Aggregation (*aggregate)(const O& options, const TrialTables& tables);
  /// The metric `compare --summary` sets side by side (optional).
  HeadlineMetric (*headline)(const O& options) = nullptr;
  /// The study's label table (Aggregation::labels; optional). Labels the aggregation sets
  /// itself (e.g. for names made from the config) win.
  const Labels& (*labels)() = nullptr;
};

template <class O>
class TypedStudy final : public Study {
 public:
  explicit TypedStudy(StudyDefinition<O> d) : d_(std::move(d)) {}
  std::string name() const override { return d_.name; }
  std::string title() const override { return d_.title; }
  ParamSchema schema() const override { return d_.options().params(); }
  void validate(const Params& p) const override {
    if (d_.check) d_.check(d_.options().parse(p), p);
  }
  std::unique_ptr<StudyPlan> plan(const Params& p, const RunEnv& env) const override {
    return d_.plan(d_.options().parse(p), p, env);
  }
  Aggregation aggregate(const Params& p, const TrialTables& t) const override {
    Aggregation agg = d_.aggregate(d_.options().parse(p), t);
    if (d_.labels) agg.labels.insert(d_.labels().begin(), d_.labels().end());
    return agg;
  }
  std::optional<HeadlineMetric> headline_metric(const Params& p) const override {
    if (!d_.headline) return std::nullopt;
    return d_.headline(d_.options().parse(p));
  }

 private:
  StudyDefinition<O> d_;
};

template <class O>
std::unique_ptr<Study> make_study(StudyDefinition<O> definition) {
  return std::make_unique<TypedStudy<O>>(std::move(definition));
}

/// The columns of a plan's tables beyond the trial key.
struct PlanColumns {
  std::vector<std::string> inner_keys;  // tell apart the rows of one trial (e.g. "method")
  std::vector<std::string> results;
  std::vector<std::string> curves;
  std::vector<std::string> timings;
};

/// A plan whose trials are the cells of a TrialGrid, with its table columns declared once.
class GridPlan : public StudyPlan {
 public:
  GridPlan(TrialGrid grid, PlanColumns columns, bool thread_safe = true)
      : grid_(std::move(grid)),
        inner_keys_(columns.inner_keys),
        results_(columns.results),
        curves_(columns.curves),
        timings_(columns.timings),
        row_columns_(std::make_shared<const std::vector<std::string>>(row_columns(columns))),
        curve_columns_(std::make_shared<const std::vector<std::string>>(columns.curves)),
        timing_columns_(std::make_shared<const std::vector<std::string>>(columns.timings)),
        thread_safe_(thread_safe) {}

  std::size_t num_trials() const override { return grid_.size(); }
  std::vector<std::string> key_columns() const override { return grid_.columns(); }
  std::vector<Cell> trial_key(std::size_t i) const override { return grid_.key(i); }
  std::vector<std::string> inner_key_columns() const override { return inner_keys_; }
  std::vector<std::string> result_columns() const override { return results_; }
  std::vector<std::string> curve_columns() const override { return curves_; }
  std::vector<std::string> timing_columns() const override { return timings_; }
  bool thread_safe() const override { return thread_safe_; }

 protected:
  const TrialGrid& grid() const { return grid_; }
  /// A row of trials.csv set by name: the inner keys and the results (push its cells() to
  /// TrialOutput::rows, one per method).
  Row row() const { return Row(row_columns_); }
  /// A row of curves.csv or timings.csv set by name.
  Row curve_row() const { return Row(curve_columns_); }
  Row timing_row() const { return Row(timing_columns_); }
  /// For a plan whose every method sees the same input per trial (outside methods): trial i's
  /// key as an export unit's, and its id ("scene=3+camera_height_m=0.6").
  std::vector<std::pair<std::string, Cell>> trial_unit_key(std::size_t i) const {
    const std::vector<std::string> names = grid_.columns();
    const std::vector<Cell> key = grid_.key(i);
    std::vector<std::pair<std::string, Cell>> out;
    for (std::size_t k = 0; k < names.size(); ++k) out.emplace_back(names[k], key[k]);
    return out;
  }
  std::string trial_unit(std::size_t i) const { return unit_id(trial_unit_key(i)); }
  /// Every trial as its own export unit.
  std::vector<ExportUnit> trial_units() const {
    std::vector<ExportUnit> units;
    for (std::size_t i = 0; i < num_trials(); ++i)
      units.push_back({trial_unit(i), trial_unit_key(i)});
    return units;
  }

 private:
  static std::vector<std::string> row_columns(const PlanColumns& c) {
    std::vector<std::string> out = c.inner_keys;
    out.insert(out.end(), c.results.begin(), c.results.end());
    return out;
  }
  TrialGrid grid_;
  std::vector<std::string> inner_keys_, results_, curves_, timings_;
  std::shared_ptr<const std::vector<std::string>> row_columns_, curve_columns_, timing_columns_;
  bool thread_safe_;
};

}  // namespace tabletop::harness
