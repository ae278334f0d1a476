#include "icp_recognition/aggregate.hpp"
#include "icp_recognition/labels.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

#include "icp_recognition/plan.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table_ops.hpp"
#include "tabletop/harness/stage_clock.hpp"

namespace tabletop::studies::icp_recognition {
namespace {

using harness::Aggregation;
using Json = nlohmann::ordered_json;

// A figure file stem from a condition label: "+45" -> "p45", "-2.5" -> "m2_5".
std::string file_stem(std::string name) {
  for (auto& ch : name) ch = ch == '+' ? 'p' : ch == '-' ? 'm' : ch == '.' ? '_' : ch;
  return name;
}

// An object and its lying variant count as one (thesis table 7.1).
std::string merged_name(const std::string& name) {
  const std::string suffix = "_lying";
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    return name.substr(0, name.size() - suffix.size());
  return name;
}

// k of n with the rate and its Wilson 95% interval (missing for n = 0).
std::vector<Cell> rate_cells(std::size_t k, std::size_t n) {
  const Interval ci = wilson_interval(k, n);
  return {static_cast<std::int64_t>(k), static_cast<std::int64_t>(n),
          n ? number_cell(static_cast<double>(k) / static_cast<double>(n)) : Cell{},
          n ? number_cell(ci.low) : Cell{}, n ? number_cell(ci.high) : Cell{}};
}

using Outcome = std::function<std::optional<bool>(const Table&, std::size_t)>;
// Five columns (count, views, rate, interval) of a per-row outcome; rows without one are not
// counted.
std::vector<Column> rate_columns(const std::array<std::string, 5>& names, const Outcome& outcome) {
  std::vector<Column> out;
  for (std::size_t j = 0; j < names.size(); ++j)
    out.push_back({names[j], [outcome, j](const Table& t, const std::vector<std::size_t>& rows) {
                     std::size_t k = 0, n = 0;
                     for (auto r : rows)
                       if (const auto ok = outcome(t, r)) ++n, k += *ok;
                     return rate_cells(k, n)[j];
                   }});
  return out;
}

// ADD under eval.success_adds of the diagonal: the strict criterion beside ADD-S's, which counts
// a turn about a symmetry axis as an error.
Outcome add_outcome(double success) {
  return [success](const Table& t, std::size_t r) -> std::optional<bool> {
    const auto add = t.number(r, "add_m"), diag = t.number(r, "diameter_m");
    return add && diag && *add < success * *diag;
  };
}

std::optional<bool> adds_outcome(const Table& t, std::size_t r) {
  const auto v = t.number(r, "pose_ok");
  return v ? std::optional<bool>(*v > 0.5) : std::nullopt;
}

std::vector<std::string> conditions(const Options& o) {
  std::vector<std::string> c;
  for (double y : o.init_yaw_deg) c.push_back(condition_label(y));
  return c;
}

// Pose estimation with the identity known: the true model's rows per target and condition.
Table pose_table(const Options& o, const Table& t) {
  std::vector<Column> cols{stat("n", "mse_m2", Stat::kN),
                           stat("mse_mm2_mean", "mse_m2", Stat::kMean, 1e6),
                           stat("ci95_low", "mse_m2", Stat::kCi95Low, 1e6),
                           stat("ci95_high", "mse_m2", Stat::kCi95High, 1e6),
                           stat("mse_mm2_median", "mse_m2", Stat::kMedian, 1e6),
                           stat("rot_err_deg_median", "rot_err_deg", Stat::kMedian),
                           stat("trans_err_mm_mean", "trans_err_m", Stat::kMean, 1e3),
                           stat("adds_mm_mean", "adds_m", Stat::kMean, 1e3)};
  for (auto& c : rate_columns({"pose_ok", "pose_n", "rate", "rate_ci95_low", "rate_ci95_high"},
                              &adds_outcome))
    cols.push_back(std::move(c));
  const Outcome add = add_outcome(o.success_adds);
  cols.push_back(count("add_ok", {.test = [add](const Table& t, std::size_t r) {
                         return add(t, r).value_or(false);
                       }}));
  cols.push_back({"add_rate", [add](const Table& t, const std::vector<std::size_t>& rows) {
                    std::size_t k = 0, n = 0;
                    for (auto r : rows) {
                      n += adds_outcome(t, r).has_value();
                      k += add(t, r).value_or(false);
                    }
                    return n ? number_cell(static_cast<double>(k) / n) : Cell{};
                  }});
  const Table all = summarise(t, {"target", "init"}, cols, {.equal = {{"true_model", "1"}}},
                              {.levels = {{"init", conditions(o)}}});
  Table out(all.columns());
  for (std::size_t r = 0; r < all.size(); ++r)
    if (*all.number(r, "n") > 0) out.add_row(all.rows()[r]);
  return out;
}

Table per_orientation_table(const Table& t, const std::string& view_col) {
  Table out(std::vector<std::string>{"target", "init", "object", view_col, "mse_mm2", "adds_mm",
                                     "rot_err_deg"});
  auto scaled = [&](std::size_t r, const char* col, double f) {
    const auto v = t.number(r, col);
    return v ? number_cell(*v * f) : Cell{};
  };
  for (auto r : rows_where(t, {.equal = {{"true_model", "1"}, {"init_kind", "condition"}}}))
    out.add_row({t.text(r, "target"), t.text(r, "init"), t.text(r, "object"), t.text(r, view_col),
                 scaled(r, "mse_m2", 1e6), scaled(r, "adds_m", 1e3), scaled(r, "rot_err_deg", 1)});
  return out;
}

// Recognition by registration (eq. 7.6): per (target, condition) and view, the model of lowest
// final error (ties: the earlier model); views in (object, view) order.
struct Decision {
  std::string object, predicted;
};
using ViewKey = std::pair<std::string, std::string>;  // object, view
struct Decisions {
  std::map<std::pair<std::string, std::string>, std::map<ViewKey, Decision>> by;  // (target, init)
  std::size_t max_models = 0;  // models registered per view at most
};

Decisions decide(const Table& t, const std::string& view_col) {
  Decisions d;
  std::map<std::tuple<std::string, std::string, std::string, std::string>, double> best;
  std::map<std::tuple<std::string, std::string, std::string, std::string>, std::size_t> models;
  for (auto r : rows_where(t, {.equal = {{"init_kind", "condition"}}})) {
    const std::string object = t.text(r, "object"), view = t.text(r, view_col);
    const std::string target = t.text(r, "target"), init = t.text(r, "init");
    const auto key = std::make_tuple(object, view, target, init);
    const double mse = *t.number(r, "mse_m2");
    d.max_models = std::max(d.max_models, ++models[key]);
    auto it = best.find(key);
    if (it == best.end() || mse < it->second) {
      best[key] = mse;
      d.by[{target, init}][{object, view}] = {object, t.text(r, "model")};
    }
  }
  return d;
}

struct RecognitionTables {
  Table rates{std::vector<std::string>{"init", "target", "correct", "n", "rate", "ci95_low",
                                       "ci95_high", "correct_merged", "n_merged", "rate_merged",
                                       "merged_ci95_low", "merged_ci95_high"}};
  Table layout,
      confusion{std::vector<std::string>{"target", "init", "true_object", "predicted", "count"}};
  Table f1{std::vector<std::string>{"target", "init", "class", "support", "predicted", "precision",
                                    "recall", "f1"}};
  Table mcnemar{std::vector<std::string>{"init", "a", "b", "only_a", "only_b", "p_value"}};
};

// Confusion counts and per-class precision, recall and F1 (lying variants merged) of one
// (target, condition).
void add_classes(const std::string& tg, const std::string& init,
                 const std::map<ViewKey, Decision>& views, RecognitionTables& rt) {
  std::map<std::pair<std::string, std::string>, std::int64_t> counts;
  std::map<std::string, std::array<std::int64_t, 3>> cls;  // tp, support, predicted
  for (const auto& [view, d] : views) {
    ++counts[{d.object, d.predicted}];
    auto& a = cls[merged_name(d.object)];
    ++a[1];
    a[0] += merged_name(d.predicted) == merged_name(d.object);
    ++cls[merged_name(d.predicted)][2];
  }
  for (const auto& [pair, n] : counts) rt.confusion.add_row({tg, init, pair.first, pair.second, n});
  for (const auto& [name, a] : cls) {
    const double prec = a[2] ? static_cast<double>(a[0]) / a[2] : NAN;
    const double recall = a[1] ? static_cast<double>(a[0]) / a[1] : NAN;
    const double f = (a[0] > 0) ? 2 * prec * recall / (prec + recall) : 0.0;
    rt.f1.add_row({tg, init, name, a[1], a[2], a[2] ? number_cell(prec) : Cell{},
                   a[1] ? number_cell(recall) : Cell{}, a[1] ? number_cell(f) : Cell{}});
  }
}

RecognitionTables recognition_tables(const Decisions& d, const std::vector<std::string>& inits,
                                     const std::vector<std::string>& targets) {
  RecognitionTables rt;
  std::vector<std::string> layout_cols{"init"};
  layout_cols.insert(layout_cols.end(), targets.begin(), targets.end());
  rt.layout = Table(layout_cols);
  for (const auto& init : inits) {
    std::vector<Cell> layout_row{init};
    std::map<std::string, std::map<ViewKey, bool>> merged_correct;  // target -> view -> correct
    for (const auto& tg : targets) {
      const auto it = d.by.find({tg, init});
      if (it == d.by.end() || it->second.empty()) {
        layout_row.emplace_back(Cell{});
        continue;
      }
      std::size_t plain = 0, merged = 0;
      for (const auto& [view, dec] : it->second) {
        plain += dec.predicted == dec.object;
        const bool mc = merged_name(dec.predicted) == merged_name(dec.object);
        merged += mc;
        merged_correct[tg][view] = mc;
      }
      const std::size_t n = it->second.size();
      std::vector<Cell> row{init, tg};
      for (auto& c : rate_cells(plain, n)) row.push_back(c);
      for (auto& c : rate_cells(merged, n)) row.push_back(c);
      rt.rates.add_row(row);
      layout_row.push_back(number_cell(static_cast<double>(merged) / static_cast<double>(n)));
      add_classes(tg, init, it->second, rt);
    }
    rt.layout.add_row(layout_row);
    for (std::size_t x = 0; x < targets.size(); ++x)
      for (std::size_t y = x + 1; y < targets.size(); ++y) {
        std::size_t only_a = 0, only_b = 0;
        const auto& b = merged_correct[targets[y]];
        for (const auto& [view, ca] : merged_correct[targets[x]]) {
          const auto it = b.find(view);
          if (it == b.end()) continue;
          only_a += ca && !it->second;
          only_b += !ca && it->second;
        }
        rt.mcnemar.add_row({init, targets[x], targets[y], static_cast<std::int64_t>(only_a),
                            static_cast<std::int64_t>(only_b),
                            number_cell(mcnemar_exact(only_a, only_b))});
      }
  }
  return rt;
}

void add_recognition(const Options& o, const Table& t, const std::string& view_col,
                     Aggregation& agg) {
  const Decisions d = decide(t, view_col);
  if (d.max_models <= 1) return;  // the true model only: nothing to recognise
  RecognitionTables rt = recognition_tables(d, conditions(o), distinct_values(t, "target"));
  agg.tables.push_back(
      {"recognition",
       "Recognition by registration (eq. 7.6: the model of lowest final error), per initial "
       "pose and target: views recognised, views, rate and Wilson 95% interval; `merged` "
       "counts an object and its lying variant as one",
       std::move(rt.rates)});
  agg.tables.push_back({"recognition_table",
                        "Recognition rate, an object and its lying variant counted as one "
                        "(thesis table 7.1 layout: rows = initial pose, columns = target)",
                        std::move(rt.layout)});
  agg.tables.push_back({"confusion",
                        "Confusion counts per target and initial pose: true object, "
                        "recognised model",
                        std::move(rt.confusion)});
  agg.tables.push_back({"f1",
                        "Per class (lying variants merged): views of the class (support), "
                        "views recognised as it, precision, recall and F1",
                        std::move(rt.f1)});
  agg.tables.push_back({"paired_tests",
                        "Exact McNemar tests between targets on the same views (merged "
                        "recognition): views only a got right, only b, two-sided p",
                        std::move(rt.mcnemar)});
  for (const auto& init : conditions(o)) {
    Json f{
        {"kind", "confusion"},
        {"table", "tables/confusion.csv"},
        {"facet", "target"},
        {"filter", {{"init", init}}},
        {"title", "Recognition by registration, initial pose " + harness::label(labels(), init)}};
    agg.figures.push_back({file_stem("confusion_" + init),
                           "Confusion matrices (rows: true object, columns: recognised "
                           "model; colour: share of the row) per target, initial pose " +
                               init + ".",
                           f.dump()});
  }
}

// The convergence basin of the true model, by either criterion: per target (in the targets'
// order), initial yaw and shift.
void add_basin(const Options& o, const Table& t, Aggregation& agg) {
  const auto targets = distinct_values(t, "target");
  auto groups =
      group_by(t, {"target", "init_yaw_deg", "init_shift_m"}, {.equal = {{"init_kind", "sweep"}}},
               {.order = GroupOrder::kFirstAppearance});
  if (groups.empty()) return;
  auto rank = [&](const Group& g) {
    const std::string tg = format_cell(g.key[0]);
    return std::make_tuple(std::find(targets.begin(), targets.end(), tg) - targets.begin(),
                           *t.number(g.rows.front(), "init_yaw_deg"),
                           *t.number(g.rows.front(), "init_shift_m"));
  };
  std::sort(groups.begin(), groups.end(),
            [&](const Group& a, const Group& b) { return rank(a) < rank(b); });
  Table basin(std::vector<std::string>{"criterion", "target", "yaw_deg", "shift_m", "ok", "n",
                                       "mean", "ci95_low", "ci95_high", "adds_mm_median",
                                       "rot_err_deg_median"});
  const Outcome add = add_outcome(o.success_adds);
  for (const std::string criterion : {"ADD-S", "ADD"})
    for (const Group& g : groups) {
      std::size_t k = 0;
      std::vector<double> adds_mm, rot;
      for (auto r : g.rows) {
        k += criterion == "ADD" ? add(t, r).value_or(false) : adds_outcome(t, r).value_or(false);
        adds_mm.push_back(*t.number(r, "adds_m") * 1e3);
        rot.push_back(*t.number(r, "rot_err_deg"));
      }
      std::vector<Cell> row{criterion, g.key[0], number_cell(std::get<1>(rank(g))),
                            number_cell(std::get<2>(rank(g)))};
      for (auto& c : rate_cells(k, g.rows.size())) row.push_back(c);
      row.push_back(number_cell(summarize(adds_mm).median));
      row.push_back(number_cell(summarize(rot).median));
      basin.add_row(row);
    }
  agg.tables.push_back(
      {"basin",
       "Convergence basin: the true model registered from the true pose turned by yaw_deg "
       "and shifted by shift_m; poses correct by ADD-S (indifferent to symmetries) or by ADD "
       "under eval.success_adds of the model's diagonal (count, views, rate `mean` with "
       "Wilson 95% interval); the median ADD-S [mm] and rotation error [deg] (meaningless "
       "about a symmetry axis)",
       basin});
  for (const std::string criterion : {"ADD-S", "ADD"})
    for (double shift : o.sweep.run ? o.sweep.shift_m : std::vector<double>{}) {
      Json f{{"kind", "bar_ci"},
             {"table", "tables/basin.csv"},
             {"group", "yaw_deg"},
             {"hue", "target"},
             {"filter", {{"criterion", criterion}, {"shift_m", number_label(shift)}}},
             {"title", "Correct poses (" + harness::label(labels(), criterion) +
                           ") by initial yaw offset, shift " + number_label(shift) + " m"},
             {"ylabel", "share of views with a correct pose"}};
      const std::string stem =
          file_stem("basin_" + std::string(criterion == "ADD" ? "add" : "adds") + "_shift_" +
                    number_label(shift));
      agg.labels[stem] =
          "Convergence basin (" + criterion + ", " +
          (shift == 0 ? std::string("no shift") : number_label(shift * 100) + " cm shift") + ")";
      agg.figures.push_back(
          {stem,
           "Share of views whose true model converged to a correct pose (" + criterion +
               "), per initial yaw offset, with Wilson 95% intervals; initial shift " +
               number_label(shift) + " m.",
           f.dump()});
    }
}

// Time per registration and per correspondence (wall clock: not deterministic).
Table registration_time(const Table& t, const Table& timings) {
  Table out(std::vector<std::string>{"target", "registrations", "seconds", "ms_per_registration",
                                     "queries", "us_per_query"});
  for (const auto& tg : distinct_values(t, "target")) {
    double secs = 0, regs = 0, queries = 0;
    for (auto r : rows_where(timings, {.equal = {{"stage", "icp_" + tg}}})) {
      secs += timings.number(r, "seconds").value_or(0);
      regs += timings.number(r, "registrations").value_or(0);
      queries += timings.number(r, "queries").value_or(0);
    }
    if (regs == 0) continue;
    out.add_row({tg, number_cell(regs), number_cell(secs), number_cell(1e3 * secs / regs),
                 number_cell(queries), number_cell(1e6 * secs / queries)});
  }
  return out;
}

}  // namespace

Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  agg.headline = "recognition_table";
  // The view's column beside the object: the orientation (synthetic) or the frame (recorded).
  const std::string view_col = t.has_column("orientation_deg") ? "orientation_deg" : "frame";
  agg.tables.push_back(
      {"pose",
       "Pose estimation with the identity known (the true model), per target and initial pose: "
       "final (weighted) mean squared error [mm^2] (mean, 95% interval, median), "
       "median rotation error [deg], mean translation error and ADD-S [mm], and the poses with "
       "ADD-S under eval.success_adds of the model's diagonal (count, views, rate, Wilson 95%); "
       "add_ok / add_rate: the same with ADD, which counts turns about a symmetry axis as errors",
       pose_table(o, t)});
  agg.tables.push_back({"pose_per_orientation",
                        "Every view's final error [mm^2], ADD-S [mm] and rotation error [deg] "
                        "with the true model (the box plots' data)",
                        per_orientation_table(t, view_col)});
  add_recognition(o, t, view_col, agg);
  add_basin(o, t, agg);
  agg.tables.push_back({"registration_time",
                        "Wall time per registration [ms] and per closest-point query [us] "
                        "(one thread per trial), per target",
                        registration_time(t, tt.timings), false});
  agg.tables.push_back({"timing", "Wall time per stage and view [s]",
                        harness::stage_timing_table(tt.timings), false});
  for (const auto& init : conditions(o)) {
    Json f{{"kind", "box"},
           {"table", "tables/pose_per_orientation.csv"},
           {"value", "mse_mm2"},
           {"group", view_col},
           {"hue", "target"},
           {"filter", {{"init", init}}},
           {"title",
            "Final registration error, true model, initial pose " + harness::label(labels(), init)},
           {"ylabel", "(weighted) mean squared error [mm²]"}};
    agg.figures.push_back({file_stem("pose_error_" + init),
                           "Final (weighted) mean squared error of the true model per "
                           "orientation and target, initial pose " +
                               init + ".",
                           f.dump()});
  }
  agg.notes_markdown =
      "Each object stands (or lies) on the table in every orientation and is seen by study "
      "5's stereo camera; the view is completed by the symmetry search. Targets: `original` "
      "is the view's cloud after outlier removal, `completed` adds the mirrored points, "
      "`weighted` is the completed cloud with every point weighted by its plausibility "
      "(originals: symmetry.plaus_max) in weighted ICP. Every data point is paired with its "
      "closest model point, so the error (eq. 7.3) is over the target's points. Models are "
      "uniform samples of the true meshes; a model's initial pose is its own table pose at "
      "the view's orientation, turned about the vertical by the condition's angle. "
      "Recognition picks the model of lowest final error; with the weighted target that is "
      "the weighted error.";
  return agg;
}

}  // namespace tabletop::studies::icp_recognition
