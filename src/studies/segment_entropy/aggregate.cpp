#include "segment_entropy/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table_ops.hpp"
#include "tabletop/segment/detection.hpp"
#include "tabletop/segment/entropy_features.hpp"

namespace tabletop::studies::segment_entropy {
namespace {

using harness::Aggregation;
using Json = nlohmann::ordered_json;

struct FeatureSet {
  std::string name;
  std::vector<std::string> columns;
};

// The single features, the protocol's two groups and the combined vector of eq. 5.2.
std::vector<FeatureSet> feature_sets() {
  std::vector<FeatureSet> sets;
  for (segment::Feature f : segment::all_features()) {
    sets.push_back({segment::feature_name(f), {segment::feature_name(f)}});
  }
  sets.push_back({"xyz_scene", {"grid_x", "grid_y", "grid_z"}});
  sets.push_back({"xyz_bb", {"bb_x", "bb_y", "bb_z"}});
  FeatureSet combined{"combined", {}};
  for (segment::Feature f : segment::combined_features()) {
    combined.columns.push_back(segment::feature_name(f));
  }
  sets.push_back(combined);
  return sets;
}

// What a detection evaluation trains on and tests on. Within a source the splits divide its
// constructed segments; a transfer trains on the synthetic constructed segments and tests on a
// whole set: a recorded source's constructed segments, or any source's bottom-up clusters (the
// hypotheses a robot would get; fragments left out).
struct Evaluation {
  std::string label;       // the figures' facet and hue
  std::string source;      // tested on
  std::string trained_on;  // a source
  std::string segments;    // constructed | clusters
};

std::vector<std::size_t> detection_rows(const Table& curves, const std::string& source,
                                        const std::string& segments) {
  const bool clusters = segments == "clusters";
  return rows_where(curves, {.equal = {{"source", source}},
                             .ok_only = false,
                             .test = [clusters](const Table& t, std::size_t r) {
                               return (t.text(r, "kind") == "cluster") == clusters &&
                                      t.text(r, "truth") != "fragment";
                             }});
}

struct Pool {
  std::vector<std::size_t> rows;
  std::vector<int> labels;  // 1 = incorrect
  long incorrect = 0, correct = 0;
};

Pool pool_of(const Table& curves, const std::string& source, const std::string& segments) {
  Pool p;
  p.rows = detection_rows(curves, source, segments);
  for (std::size_t r : p.rows) p.labels.push_back(curves.text(r, "truth") == "incorrect");
  p.incorrect = std::count(p.labels.begin(), p.labels.end(), 1);
  p.correct = static_cast<long>(p.labels.size()) - p.incorrect;
  return p;
}

Eigen::MatrixXd features_of(const Table& curves, const Pool& p, const FeatureSet& fs) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(p.rows.size()),
                    static_cast<Eigen::Index>(fs.columns.size()));
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    for (std::size_t c = 0; c < fs.columns.size(); ++c) {
      x(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) =
          curves.number(p.rows[k], fs.columns[c]).value_or(NAN);
    }
  }
  return x;
}

struct DetectionTables {
  Table summary{std::vector<std::string>{
      "evaluation", "source", "trained_on", "segments", "feature_set", "features", "n_correct",
      "n_incorrect", "splits", "auc_decision_mean", "auc_decision_std", "auc_decision_ci95_low",
      "auc_decision_ci95_high", "auc_probability_mean", "auc_probability_std",
      "platt_inverted_splits"}};
  Table splits{std::vector<std::string>{"evaluation", "feature_set", "split", "c", "gamma",
                                        "cv_accuracy", "test_correct", "test_incorrect",
                                        "auc_decision", "auc_probability", "platt_inverted"}};
  Table roc{std::vector<std::string>{"evaluation", "feature_set", "fpr", "tpr"}};
  Table bars{
      std::vector<std::string>{"evaluation", "feature_set", "mean", "ci95_low", "ci95_high"}};
  std::vector<std::string> skipped;  // why an evaluation did not run, for the report
};

// The evaluations the sources allow: within each source that has more than train_per_class
// constructed segments of each class; transfers from synthetic when synthetic has at least that
// many, to every recorded source's constructed segments and to every source's clusters, where
// the test set holds both classes.
std::vector<Evaluation> evaluations(const Table& curves, const Options& o, DetectionTables& out) {
  const long n = o.detection.train_per_class;
  auto counts = [](const Pool& p) {
    return std::to_string(p.correct) + " correct and " + std::to_string(p.incorrect) + " incorrect";
  };
  std::vector<Evaluation> evals;
  for (const std::string& source : o.sources) {
    const Pool p = pool_of(curves, source, "constructed");
    if (p.incorrect > n && p.correct > n) {
      evals.push_back({source, source, source, "constructed"});
    } else {
      out.skipped.push_back(source + " has " + counts(p) +
                            " constructed segments: too few for splits of detection."
                            "train_per_class = " +
                            std::to_string(n) + " of each class and a test set");
    }
  }
  const bool synthetic =
      std::find(o.sources.begin(), o.sources.end(), "synthetic") != o.sources.end();
  if (!synthetic) return evals;
  const Pool train = pool_of(curves, "synthetic", "constructed");
  if (train.incorrect < n || train.correct < n) return evals;
  for (const std::string& source : o.sources) {
    for (const std::string segments : {"constructed", "clusters"}) {
      if (source == "synthetic" && segments == std::string("constructed")) continue;
      const Pool p = pool_of(curves, source, segments);
      const std::string label = source + (segments == std::string("clusters") ? " clusters" : "") +
                                " (trained on synthetic)";
      const long m = o.detection.min_test_per_class;
      if (p.incorrect >= m && p.correct >= m) {
        evals.push_back({label, source, "synthetic", segments});
      } else {
        out.skipped.push_back(label + ": the test set has " + counts(p) +
                              " segments, fewer than detection.min_test_per_class = " +
                              std::to_string(o.detection.min_test_per_class) + " of a class");
      }
    }
  }
  return evals;
}

void detect(const Table& curves, const Evaluation& e, const Options& o, std::uint64_t seed,
            DetectionTables& out) {
  const Pool train = pool_of(curves, e.trained_on, "constructed");
  const bool within = e.trained_on == e.source && e.segments == "constructed";
  const Pool test = within ? train : pool_of(curves, e.source, e.segments);
  for (const FeatureSet& fs : feature_sets()) {
    segment::DetectionParams p;
    p.train_per_class = o.detection.train_per_class;
    p.splits = o.detection.splits;
    p.grid = o.detection.svm;
    // One seed per evaluation, the same for every feature set: the feature sets are scored on the
    // same splits (and libsvm's folds), so their AUCs pair split by split.
    p.seed = Rng::derive(seed, "segment-entropy/detection/" + e.label, 0).next_u64();
    const Eigen::MatrixXd x = features_of(curves, train, fs);
    const segment::DetectionResult r =
        within ? segment::evaluate_detection(x, train.labels, p)
               : segment::evaluate_transfer(x, train.labels, features_of(curves, test, fs),
                                            test.labels, p);
    std::vector<double> auc_d, auc_p;
    std::int64_t inverted = 0;
    for (std::size_t k = 0; k < r.splits.size(); ++k) {
      const segment::DetectionSplit& s = r.splits[k];
      auc_d.push_back(s.auc_decision);
      auc_p.push_back(s.auc_probability);
      inverted += s.platt_inverted;
      out.splits.add_row({e.label, fs.name, static_cast<std::int64_t>(k), s.c, s.gamma,
                          s.cv_accuracy, static_cast<std::int64_t>(s.test_correct),
                          static_cast<std::int64_t>(s.test_incorrect), s.auc_decision,
                          s.auc_probability, static_cast<std::int64_t>(s.platt_inverted)});
    }
    const Summary d = summarize(auc_d), pr = summarize(auc_p);
    std::string joined;
    for (const std::string& c : fs.columns) joined += (joined.empty() ? "" : " ") + c;
    out.summary.add_row(
        {e.label, e.source, e.trained_on, e.segments, fs.name, joined,
         static_cast<std::int64_t>(test.correct), static_cast<std::int64_t>(test.incorrect),
         static_cast<std::int64_t>(r.splits.size()), stat_cell(d, Stat::kMean),
         stat_cell(d, Stat::kStd), stat_cell(d, Stat::kCi95Low), stat_cell(d, Stat::kCi95High),
         stat_cell(pr, Stat::kMean), stat_cell(pr, Stat::kStd), inverted});
    out.bars.add_row({e.label, fs.name, stat_cell(d, Stat::kMean), stat_cell(d, Stat::kCi95Low),
                      stat_cell(d, Stat::kCi95High)});
    for (std::size_t g = 0; g < r.fpr_grid.size(); ++g) {
      out.roc.add_row({e.label, fs.name, r.fpr_grid[g], r.mean_tpr[g]});
    }
  }
}

// Repair methods against each other on the same scenes: mean difference of the share of points
// labelled right, scenes where the first is better, exact Wilcoxon p, Holm over the pairs.
Table repair_paired(const Table& trials, const Options& o) {
  Table out(std::vector<std::string>{"source", "method", "baseline", "n_pairs", "mean_difference",
                                     "method_better", "wilcoxon_p", "p_holm"});
  std::vector<std::pair<std::string, std::string>> pairs = {
      {"dialog", "none"}, {"dialog", "clicks"}, {"clicks", "none"}};
  const auto& ms = o.repair.methods;
  for (const std::string& m : distinct_values(trials, "method"))  // outside methods (score)
    if (std::find(ms.begin(), ms.end(), m) == ms.end())
      for (const std::string& base : ms) pairs.emplace_back(m, base);
  for (const std::string& source : distinct_values(trials, "source")) {
    std::vector<std::vector<Cell>> rows;
    std::vector<double> ps;
    for (const auto& [m, base] : pairs) {
      const std::vector<std::string> present = distinct_values(trials, "method");
      if (std::find(present.begin(), present.end(), m) == present.end() ||
          std::find(ms.begin(), ms.end(), base) == ms.end())
        continue;
      std::vector<double> a, b, d;
      paired_values(trials, "scene", {.equal = {{"source", source}, {"method", m}}},
                    "labelled_right", {.equal = {{"source", source}, {"method", base}}},
                    "labelled_right", a, b);
      if (a.empty()) continue;
      for (std::size_t k = 0; k < a.size(); ++k) d.push_back(a[k] - b[k]);
      const PairedTest w = wilcoxon_signed_rank(a, b);
      rows.push_back({source, m, base, static_cast<std::int64_t>(a.size()),
                      number_cell(summarize(d).mean), static_cast<std::int64_t>(w.wins_a),
                      number_cell(w.p_value)});
      ps.push_back(w.p_value);
    }
    const std::vector<double> adj = holm_adjust(ps);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      rows[k].push_back(number_cell(adj[k]));
      out.add_row(rows[k]);
    }
  }
  return out;
}

// The example scene's labelling (artifact example/<source>/<method>.csv): the confusion of true
// objects and hypotheses matched to them, and per object precision, recall and F1.
struct ExampleTables {
  Table confusion{
      std::vector<std::string>{"source", "method", "true_object", "predicted", "count"}};
  Table f1{std::vector<std::string>{"source", "method", "object", "points", "precision", "recall",
                                    "f1"}};
};

void example_tables(const std::filesystem::path& dir, const std::string& source,
                    const std::string& method, ExampleTables& out) {
  std::ifstream in(dir / "example" / source / (method + ".csv"));
  if (!in) return;
  std::stringstream text;
  text << in.rdbuf();
  const Table t = Table::from_csv(text.str(), source + "/" + method + ".csv");
  std::map<std::pair<int, int>, int> counts;  // (object, hypothesis) -> points
  std::map<int, int> per_object, per_hyp;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const int obj = static_cast<int>(t.number(r, "object").value_or(-1));
    const int hyp = static_cast<int>(t.number(r, "hypothesis").value_or(-1));
    ++counts[{obj, hyp}];
    ++per_object[obj];
    ++per_hyp[hyp];
  }
  // Each hypothesis is named by its majority object (or "none").
  std::map<int, std::pair<int, int>> best;  // hypothesis -> (count, object)
  for (const auto& [key, n] : counts) {
    if (key.second < 0) continue;
    auto& b = best[key.second];
    if (n > b.first) b = {n, key.first};
  }
  auto name = [](int object) {
    return object < 0 ? std::string("table") : "object " + std::to_string(object);
  };
  std::map<std::pair<std::string, std::string>, int> cm;
  for (const auto& [key, n] : counts) {
    const std::string predicted = key.second < 0 ? "unlabelled"
                                                 : "h" + std::to_string(key.second) + " (" +
                                                       name(best[key.second].second) + ")";
    cm[{name(key.first), predicted}] += n;
  }
  for (const auto& [key, n] : cm) {
    out.confusion.add_row({source, method, key.first, key.second, static_cast<std::int64_t>(n)});
  }
  // F1 of each object against the hypothesis whose majority it is and that holds most of it.
  for (const auto& [obj, total] : per_object) {
    if (obj < 0) continue;
    int tp = 0, hyp_size = 0;
    for (const auto& [h, b] : best) {
      if (b.second != obj) continue;
      const int n = counts[{obj, h}];
      if (n > tp) tp = n, hyp_size = per_hyp[h];
    }
    const double precision = hyp_size > 0 ? static_cast<double>(tp) / hyp_size : 0.0;
    const double recall = static_cast<double>(tp) / total;
    const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
    out.f1.add_row(
        {source, method, name(obj), static_cast<std::int64_t>(total), precision, recall, f1});
  }
}

std::string transcript_markdown(const std::filesystem::path& dir, const Options& o) {
  std::ifstream in(dir / "transcripts" / "synthetic" /
                   ("scene " + std::to_string(o.example_scene) + ".txt"));
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  return "The dialog of the example scene (synthetic scene " + std::to_string(o.example_scene) +
         "; every scene's is under `transcripts/`):\n\n```\n" + text.str() + "```";
}

std::string roc_spec(const std::vector<std::string>& sets, const std::string& title) {
  return Json{
      {"kind", "roc"},         {"table", "tables/detection_roc.csv"}, {"series", "feature_set"},
      {"facet", "evaluation"}, {"filter", {{"feature_set", sets}}},   {"title", title}}
      .dump();
}

// Figures of the tables that have rows (plot.py fails on an empty selection).
void add_figures(Aggregation& agg, const Options& o, bool detection, bool example) {
  if (detection) {
    agg.figures.push_back({"roc_single",
                           "Mean ROC across the splits of each single entropy feature, per source.",
                           roc_spec({"hue", "bb_voxels", "grid_voxels", "bb_x", "bb_y", "bb_z",
                                     "grid_x", "grid_y", "grid_z"},
                                    "Detecting merged segments: single features")});
    agg.figures.push_back({"roc_groups",
                           "Mean ROC of the groups XYZ-scene and XYZ-BB and the combined vector.",
                           roc_spec({"xyz_scene", "xyz_bb", "combined"},
                                    "Detecting merged segments: groups and combined")});
    agg.figures.push_back(
        {"auc_bars", "AUC (decision values) per feature set, mean and 95% interval across splits.",
         Json{{"kind", "bar_ci"},
              {"table", "tables/detection_auc.csv"},
              {"group", "feature_set"},
              {"hue", "evaluation"},
              {"title", "AUC per feature"},
              {"ylabel", "AUC"}}
             .dump()});
  }
  agg.figures.push_back({"repair",
                         "Share of object points labelled right per scene, per repair method.",
                         Json{{"kind", "box"},
                              {"table", "trials.csv"},
                              {"value", "labelled_right"},
                              {"group", "method"},
                              {"hue", "source"},
                              {"title", "Segmentation repaired"},
                              {"ylabel", "points labelled right"}}
                             .dump()});
  if (!example) return;
  agg.figures.push_back({"example_confusion",
                         "The example scene: true objects against the hypotheses, per method.",
                         Json{{"kind", "confusion"},
                              {"table", "tables/example_confusion.csv"},
                              {"facet", "method"},
                              {"title", "Example scene"}}
                             .dump()});
  for (const std::string& source : o.sources) {
    agg.figures.push_back(
        {"example_" + source,
         "The example " + source +
             " scene's object points coloured by hypothesis: the truth, then each method.",
         Json{{"kind", "segmentation_example"},
              {"dir", "example/" + source},
              {"methods", o.repair.methods},
              {"title", "Example " + source + " scene before and after repair"}}
             .dump()});
  }
}

}  // namespace

Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  Aggregation agg;
  agg.headline = "detection_auc";
  DetectionTables det;
  for (const Evaluation& e : evaluations(tt.curves, o, det)) detect(tt.curves, e, o, tt.seed, det);
  agg.tables.push_back(
      {"segments",
       "Segments per source, kind (object, pair, alone: constructed; cluster: "
       "the bottom-up segmenter's) and truth by the purity rule",
       summarise(tt.curves, {"source", "kind", "truth"}, {count("segments")}, Where::all())});
  agg.tables.push_back({"detection",
                        "Detection of incorrect segments per feature set: AUC of the test "
                        "segments from the SVM's decision values and from its Platt "
                        "probabilities, mean, std and 95% interval across the splits",
                        det.summary});
  agg.tables.push_back({"detection_splits",
                        "Every split: the grid search's C, gamma and "
                        "cross-validated accuracy, the test AUCs",
                        det.splits});
  agg.tables.push_back({"detection_auc", "AUC (decision values) for the bar chart", det.bars});
  agg.tables.push_back({"detection_roc", "Mean ROC (vertical average of the splits)", det.roc});
  agg.tables.push_back(
      {"repair",
       "Repairs per source and method, across scenes: share of the object points labelled "
       "right, hypotheses, questions, splits, scenes the person called right",
       summarise_long(tt.trials, {"source", "method"},
                      {"labelled_right", "hypotheses", "correct_hypotheses", "incorrect_hypotheses",
                       "questions", "splits", "satisfied"},
                      {}, "metric", {"satisfied"})});
  agg.tables.push_back({"repair_paired",
                        "Paired by scene: share of points labelled right, exact Wilcoxon, Holm "
                        "within each source",
                        repair_paired(tt.trials, o)});
  ExampleTables ex;
  if (!tt.dir.empty()) {
    for (const std::string& source : o.sources)
      for (const std::string& m : o.repair.methods) example_tables(tt.dir, source, m, ex);
  }
  agg.tables.push_back({"example_confusion",
                        "The example scenes: points of each true object "
                        "per hypothesis (named by its majority object)",
                        ex.confusion});
  agg.tables.push_back({"example_f1",
                        "The example scenes: per object precision, recall and F1 "
                        "of its best hypothesis",
                        ex.f1});
  agg.tables.push_back(
      {"timing", "Wall time per repair [s]",
       summarise(tt.timings, {"method"},
                 {stat("n", "repair_s", Stat::kN), stat("median_s", "repair_s", Stat::kMedian),
                  stat("max_s", "repair_s", Stat::kMax)},
                 Where::all()),
       false});
  add_figures(agg, o, det.summary.size() > 0, ex.confusion.size() > 0);
  agg.notes_markdown =
      "Segments labelled by the purity rule (an object is in a segment when it gives at least " +
      number_label(o.purity.min_share) + " of its points and " +
      std::to_string(o.purity.min_object_points) +
      " points; correct = one object holding at least " + number_label(o.purity.min_coverage) +
      " of its points). Detection is evaluated within a source on its constructed segments "
      "(objects whole, touching pairs, objects alone: the splits divide them), and trained on "
      "the synthetic constructed segments and tested on a recorded source's constructed "
      "segments or on any source's bottom-up clusters (fragments left out); `segments` counts "
      "them all. Objects touch when their points come within " +
      number_label(o.segmentation.touch_distance_m) +
      " m. The person of the dialog is "
      "scripted from the ground truth (wrong rate " +
      number_label(o.repair.oracle.wrong_rate) + ", vague rate " +
      number_label(o.repair.oracle.vague_rate) + ").";
  for (const std::string& why : det.skipped) agg.notes_markdown += "\n\nNo detection: " + why + ".";
  const std::string transcript = tt.dir.empty() ? "" : transcript_markdown(tt.dir, o);
  if (!transcript.empty()) agg.notes_markdown += "\n\n" + transcript;
  return agg;
}

}  // namespace tabletop::studies::segment_entropy
