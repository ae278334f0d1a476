#include "shape_context/aggregate.hpp"
#include "shape_context/labels.hpp"

#include <nlohmann/json.hpp>
#include <optional>

#include "tabletop/core/table_ops.hpp"
#include "tabletop/harness/stage_clock.hpp"

namespace tabletop::studies::shape_context {
namespace {

using harness::Aggregation;
using Json = nlohmann::ordered_json;

// Every ok row's repeatability, where it was measured.
Table repeatability_table(const Table& t) {
  Table out(std::vector<std::string>{"training_set", "model", "h", "h_trained", "h_untrained",
                                     "points", "h_per_point"});
  for (auto r : rows_where(t, {.present = {"repeat_h"}}))
    out.add_row(
        {t.text(r, "training_set"), t.text(r, "model"), number_cell(*t.number(r, "repeat_h")),
         number_cell(*t.number(r, "repeat_h_trained")),
         number_cell(*t.number(r, "repeat_h_untrained")), t.rows()[r][t.column("repeat_points")],
         number_cell(*t.number(r, "repeat_h_per_point"))});
  return out;
}

// One row per ok trial row and degraded mask (robust_1..3 in robust.levels' order).
Table robustness_table(const Options& o, const Table& t) {
  Table out(std::vector<std::string>{"training_set", "model", "level", "deviation"});
  for (auto r : rows_where(t, {}))
    for (std::size_t l = 0; l < o.robust_levels.size(); ++l)
      if (const auto v = t.number(r, "robust_" + std::to_string(l + 1)))
        out.add_row(
            {t.text(r, "training_set"), t.text(r, "model"), o.robust_levels[l], number_cell(*v)});
  return out;
}

void add_figures(const Options& o, const Table& t, Aggregation& agg) {
  const auto sets = distinct_values(t, "training_set");
  for (const auto& s : sets) {
    Json f{
        {"kind", "roc"},
        {"table", "curves.csv"},
        {"series", "model"},
        {"filter", {{"training_set", s}}},
        {"title", "ROC of the grasping-point models, trained on " + harness::label(labels(), s)}};
    agg.figures.push_back({"roc_" + s,
                           "ROC over the test patches that show the object, one curve per model "
                           "(training set " +
                               s + ").",
                           f.dump()});
  }
  const bool jacquard = o.test_images == TestImages::kJacquard;
  const bool cornell = o.test_images == TestImages::kCornell;
  if ((jacquard || cornell) && o.map_test_views > 0)
    for (const auto& s : sets) {
      Json f{{"kind", "grasp_maps"},
             {"maps", "example/view_maps_" + s + ".json"},
             {"title", std::string(cornell ? "Grasp probability on the Cornell images, "
                                           : "Grasp probability on the Jacquard views, ") +
                           std::string(o.jacquard_protocol == JacquardProtocol::kTransfer
                                           ? "training set "
                                           : "held-out object ") +
                           s}};
      agg.figures.push_back(
          {"view_maps_" + s,
           "Each model's grasp probability per patch (colour) and its best points (crosses) on "
           "the recorded test views; dots: the labelled grasp points (rectangle centres).",
           f.dump()});
    }
  // Leave one object out trains on Jacquard alone: no synthetic repeatability images.
  const bool loo = jacquard && o.jacquard_protocol == JacquardProtocol::kLeaveOneObjectOut;
  if (o.map_images_per_class == 0 || o.repeat_images_per_class == 0 || loo) return;
  for (const auto& s : sets) {
    Json f{{"kind", "grasp_maps"},
           {"maps", "example/maps_" + s + ".json"},
           {"title",
            "Grasp probability and the best points, trained on " + harness::label(labels(), s)}};
    agg.figures.push_back({"maps_" + s,
                           "Each model's grasp probability per patch (colour) and its best "
                           "points (crosses) on one image per class; the true grasp region is "
                           "tinted magenta (training set " +
                               s + ").",
                           f.dump()});
  }
}

// How many SVM fits got a Platt sigmoid of positive slope (their probabilities, which every AUC
// and map here is made of, rank in reverse), and which.
std::string platt_note(const Table& t) {
  if (!t.has_column("svm_platt_inverted")) return "";
  std::size_t fits = 0;
  std::string inverted;
  std::size_t n_inverted = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::optional<double> v = t.number(r, "svm_platt_inverted");
    if (!v) continue;
    ++fits;
    if (*v != 1) continue;
    ++n_inverted;
    inverted +=
        (inverted.empty() ? "" : ", ") + t.text(r, "model") + " on " + t.text(r, "training_set");
  }
  if (fits == 0) return "";
  return " libsvm's Platt sigmoid came out inverted (positive slope, probabilities ranked in "
         "reverse) in " +
         std::to_string(n_inverted) + " of the " + std::to_string(fits) + " SVM fits" +
         (inverted.empty() ? "" : ": " + inverted) + " (trials.csv: svm_platt_inverted).";
}

// What was run on what, from the resolved options and the trials actually scored.
std::string notes(const Options& o, const Table& t, bool repeat) {
  // Recorded views (Jacquard and Cornell alike) label their patches by jacquard.label.
  const std::string recorded_positives = o.jacquard_label == JacquardLabel::kCentres
                                             ? "a grasp rectangle's centre"
                                             : "mostly grasp rectangles";
  const bool loo = o.test_images == TestImages::kJacquard &&
                   o.jacquard_protocol == JacquardProtocol::kLeaveOneObjectOut;
  std::string test;
  switch (o.test_images) {
    case TestImages::kSynthetic:
      test = "the test set is " + std::to_string(o.test_per_class) +
             " synthetic images per class drawn separately";
      break;
    case TestImages::kJacquard:
      test = std::string("the test set is the Jacquard-format views under `") + o.jacquard_dir +
             "` (relative paths are under the data root), positive patches those holding " +
             recorded_positives +
             (loo ? ", trained and tested leaving one object out (the training_set column names "
                    "the held-out object)"
                  : ", scored by models trained on the synthetic images");
      break;
    case TestImages::kCornell:
      test = "the test set is the Cornell-format views under `" + o.cornell_dir +
             "` (relative paths are under the data root), positive patches those holding " +
             recorded_positives + ", scored by models trained on the synthetic images";
      break;
  }
  const bool counted = t.has_column("test_patches") && t.has_column("test_positives");
  const std::vector<double> patches = counted ? values(t, "test_patches") : std::vector<double>{},
                            positives =
                                counted ? values(t, "test_positives") : std::vector<double>{};
  std::string counts;
  if (!patches.empty()) {
    const Summary n = summarize(patches, false), k = summarize(positives, false);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  " (%.0f-%.0f test patches per training set, %.0f-%.0f of them positive)", n.min,
                  n.max, k.min, k.max);
    counts = buf;
  }
  const std::string trained_on =
      loo ? std::string("The other objects' Jacquard views train each model")
          : "Synthetic labelled images of the training set's classes (`synth/grasp_images.hpp`, " +
                std::to_string(o.train_per_class) + " per class) train each model";
  std::string text =
      trained_on +
      ": per-patch shape-context and filter-bank descriptors standardised with the training "
      "statistics, SVMs with C and gamma from a cross-validated grid search, and logistic "
      "regression; " +
      test + counts + ". " +
      (loo ? "Every"
           : "A synthetic image's patch is positive when enough of it is grasp region; every") +
      " patch that shows the object is scored.";
  if (repeat)
    text += " Repeatability: the best local maxima of each model's probability map on " +
            std::to_string(o.repeat_images_per_class) +
            " images of each of the 8 classes; robustness: how far those points move when the "
            "true mask is replaced by degraded ones.";
  else
    text += " Repeatability and robustness were not run (repeat.images_per_class is 0).";
  text += platt_note(t);
  return text;
}

}  // namespace

Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  agg.headline = "auc";
  agg.tables.push_back({"best_accuracy",
                        "Best accuracy over thresholds on the test patches (thesis table 7.2 "
                        "layout: rows training sets, columns models)",
                        pivot(t, {"training_set"}, {"model"}, {first("", "best_accuracy")})});
  agg.tables.push_back({"auc", "Area under the ROC curve on the test patches",
                        pivot(t, {"training_set"}, {"model"}, {first("", "auc")})});
  if (o.test_images == TestImages::kJacquard &&
      o.jacquard_protocol == JacquardProtocol::kLeaveOneObjectOut)
    agg.tables.push_back(
        {"leave_one_object_out",
         "Leave one Jacquard object out: per model, AUC, best balanced accuracy and the "
         "majority share of the held-out object's patches, mean, std and 95% interval across "
         "the held-out objects (training_set is the held-out object)",
         summarise_long(t, {"model"}, {"auc", "best_balanced_accuracy", "majority_accuracy"})});
  agg.tables.push_back(
      {"balanced_accuracy",
       "Best balanced accuracy over thresholds (mean of the true-positive and true-negative "
       "rates: 0.5 for predicting one class), and the majority class's share of the test "
       "patches, which the best accuracy reaches by predicting one class",
       pivot(
           t, {"training_set"}, {"model"},
           {first("balanced", "best_balanced_accuracy"), first("majority", "majority_accuracy")})});
  // Repeatability and robustness run only with repeat.images_per_class > 0 (robustness also
  // needs robust.levels): a part that was not run has no table.
  const auto measured = [&](const std::string& col) {
    return t.has_column(col) && !values(t, col).empty();
  };
  const bool repeat = o.repeat_images_per_class > 0 && measured("repeat_h");
  const bool robust = o.repeat_images_per_class > 0 && !o.robust_levels.empty() &&
                      (measured("robust_1") || measured("robust_2") || measured("robust_3"));
  if (robust)
    agg.tables.push_back({"robustness",
                          "Deviation of the best points under each degraded mask from those "
                          "under the true mask: per image the mean over its points of the "
                          "distance to the nearest reference point over the image diagonal (both "
                          "in patches), averaged over the repeatability images (our reading of "
                          "eq. 7.18-7.19); 0 = unchanged, lower is more robust",
                          robustness_table(o, t)});
  if (repeat)
    agg.tables.push_back({"repeatability",
                          "Repeatability h = sum over images and best points of exp(-d^2 / 2), d "
                          "the distance to the nearest grasp label's border over twice its major "
                          "axis (0 inside; points beyond 3 sigma count 0), split into the "
                          "training set's classes and the others; higher is better",
                          repeatability_table(t)});
  agg.tables.push_back({"timing", "Wall time per stage and training set [s]",
                        harness::stage_timing_table(tt.timings), false});
  add_figures(o, t, agg);
  agg.notes_markdown = notes(o, t, repeat);
  return agg;
}

}  // namespace tabletop::studies::shape_context
