// Study 7's trials (thesis sec. 7.4): grasping points from global shape against local
// appearance. A trial is one training set: synthetic labelled images of its classes (training
// and test images drawn separately, or the Jacquard views as the test set), per-patch
// shape-context and filter-bank descriptors, the four models trained on balanced patch samples,
// and each scored on every test patch that shows the object (ROC, AUC, the best accuracy over
// thresholds); then the repeatability of each model's best points on images of all 8 classes,
// and how far those points move under degraded masks.
#include "shape_context/plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "recorded/recorded_scenes.hpp"
#include "shape_context/images.hpp"
#include "shape_context/methods.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/grasp/backdrop.hpp"
#include "tabletop/grasp/repeatability.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/io/grasp_images.hpp"

namespace tabletop::studies::shape_context {
namespace {

using harness::StageClock;
using harness::TrialOutput;
using Json = nlohmann::ordered_json;

// A repeatability image: of any class, trained or not, with its grasp labels and the features
// under each degraded mask.
struct RepeatImage {
  ImageFeatures f;
  Mask grasp;
  std::vector<grasp::GraspLabel> labels;
  bool trained = false;
  std::string cls;
  std::int64_t index = 0;
  std::vector<ImageFeatures> degraded;  // one per robust.levels entry
};

struct Images {
  std::vector<ImageFeatures> train, test;
  std::vector<RepeatImage> repeat;
  std::vector<std::size_t> test_views;  // Jacquard tests: each test image's index in the views
};

// The images of a trial as its models see them (`tabletop export`): each rendering with its
// name, and each repeatability image's degraded masks (one per robust level).
struct Renderings {
  std::vector<synth::Rendering> train, test, repeat;
  std::vector<std::string> train_names, test_names, repeat_names;
  std::vector<std::vector<Mask>> repeat_masks;
};

// A model's probability map of repeatability image k under mask level l (-1: the true mask).
using MapOf = std::function<std::vector<double>(std::size_t k, int l)>;

// An image's patches in the order of the exported patches.csv files: row-major (v, then w).
std::size_t patch_count(const ImageFeatures& f) {
  return static_cast<std::size_t>(f.sc.cols) * static_cast<std::size_t>(f.sc.rows);
}

// Patches (image, patch) with their labels.
struct Patches {
  std::vector<std::pair<std::size_t, std::size_t>> at;
  std::vector<int> y;
  std::int64_t positives = 0;
};

// A model trained on standardised features: p(grasp) of a raw feature row.
struct Fitted {
  Eigen::RowVectorXd mean, sd;  // the training statistics (constant features: sd 1)
  grasp::LogisticModel logistic;
  learn::SvmModel svm;
  bool use_svm = true;
  Cell c, gamma, cv_accuracy;  // the SVM's grid-search optimum
  // libsvm's Platt sigmoid came out with a positive slope: its probabilities rank in reverse.
  bool platt_inverted = false;
  double probability(const Eigen::VectorXd& standardised) const {
    return use_svm ? svm.probability(standardised) : logistic.probability(standardised);
  }
};

// The feature matrix of patches for a model.
Eigen::MatrixXd design(const std::vector<ImageFeatures>& imgs, const Patches& p, const Model& m) {
  std::vector<double> flat;
  for (const auto& [img, q] : p.at) append_row(imgs[img], q, m.shape_context, m.filter_bank, &flat);
  const Eigen::Index d = p.at.empty() ? 0 : static_cast<Eigen::Index>(flat.size() / p.at.size());
  Eigen::MatrixXd x(static_cast<Eigen::Index>(p.at.size()), d);
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    for (Eigen::Index c = 0; c < d; ++c) x(r, c) = flat[static_cast<std::size_t>(r * d + c)];
  return x;
}

// The best accuracy over thresholds (sweeping the sorted scores) and its threshold.
std::pair<double, double> best_accuracy(const std::vector<double>& score, const std::vector<int>& y,
                                        std::int64_t positives) {
  std::vector<std::size_t> order(score.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return score[a] > score[b]; });
  const double n = static_cast<double>(score.size());
  double tp = 0, fp = 0, best = (n - positives) / n, threshold = INFINITY;
  for (std::size_t k = 0; k < order.size(); ++k) {
    (y[order[k]] ? tp : fp) += 1;
    if (k + 1 < order.size() && score[order[k + 1]] == score[order[k]]) continue;
    const double acc = (tp + (n - positives - fp)) / n;
    if (acc > best) best = acc, threshold = score[order[k]];
  }
  return {best, threshold};
}

// The best balanced accuracy (mean of the true-positive and true-negative rates) over the same
// thresholds; 0.5 for a trivial threshold, so a model gains only by separating the classes.
double best_balanced_accuracy(const std::vector<double>& score, const std::vector<int>& y,
                              std::int64_t positives) {
  std::vector<std::size_t> order(score.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return score[a] > score[b]; });
  const double p = static_cast<double>(positives);
  const double q = static_cast<double>(score.size()) - p;
  if (p == 0 || q == 0) return NAN;
  double tp = 0, fp = 0, best = 0.5;
  for (std::size_t k = 0; k < order.size(); ++k) {
    (y[order[k]] ? tp : fp) += 1;
    if (k + 1 < order.size() && score[order[k + 1]] == score[order[k]]) continue;
    best = std::max(best, 0.5 * (tp / p + (q - fp) / q));
  }
  return best;
}

// Repeatability (thesis sec. 7.4.4) and robustness (our reading of eq. 7.18-7.19) of a model.
struct Repeatability {
  double h = 0, h_trained = 0, h_untrained = 0;
  std::int64_t points = 0;
  std::vector<double> deviation;  // per level, mean over the images it could be measured on
  std::vector<int> images;
};

// A Jacquard view's object: its name after the first '_' (<view>_<object id>).
std::string object_of(const std::string& view_name) {
  const auto cut = view_name.find('_');
  return cut == std::string::npos ? view_name : view_name.substr(cut + 1);
}

bool leave_one_out(const Options& o) {
  return o.test_images == TestImages::kJacquard &&
         o.jacquard_protocol == JacquardProtocol::kLeaveOneObjectOut;
}

// The Jacquard objects, sorted (the trials of leave one object out).
std::vector<std::string> objects_of(const std::vector<io::LabelledImage>& views) {
  std::vector<std::string> ids;
  for (const auto& v : views) ids.push_back(object_of(v.name));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

// The trial keys: the training sets, or with leave one object out the held-out objects.
std::vector<Cell> training_set_keys(const Options& o, const std::vector<io::LabelledImage>& views) {
  if (leave_one_out(o)) {
    const std::vector<std::string> ids = objects_of(views);
    return std::vector<Cell>(ids.begin(), ids.end());
  }
  return std::vector<Cell>(o.training_sets.begin(), o.training_sets.end());
}

class ScPlan final : public harness::GridPlan {
 public:
  ScPlan(const Options& o, const harness::RunEnv& env, std::vector<io::LabelledImage> jacquard)
      : GridPlan(TrialGrid().add("training_set", training_set_keys(o, jacquard)),
                 {.inner_keys = {"model"},
                  .results = {"dim",
                              "train_patches",
                              "test_patches",
                              "test_positives",
                              "auc",
                              "best_accuracy",
                              "best_threshold",
                              "majority_accuracy",
                              "best_balanced_accuracy",
                              "svm_c",
                              "svm_gamma",
                              "svm_cv_accuracy",
                              "svm_platt_inverted",
                              "repeat_h",
                              "repeat_h_trained",
                              "repeat_h_untrained",
                              "repeat_points",
                              "repeat_h_per_point",
                              "robust_1",
                              "robust_2",
                              "robust_3"},
                  .curves = {"model", "fpr", "tpr"},
                  .timings = {"stage", "seconds"}},
                 // libsvm's rand() is seeded per call (deliberate-seed): one trial per
                 // process.
                 false),
        o_(o),
        seed_(env.seed),
        jacquard_(std::move(jacquard)),
        objects_(objects_of(jacquard_)),
        external_(env.external) {
    harness::refuse_builtin_name(external_, models().names(), "a model of shape-context");
  }

  TrialOutput run_trial(std::size_t i) const override {
    TrialOutput out;
    StageClock clock(out);
    const bool loo = leave_one_out(o_);
    const std::string set = set_of(i);
    const Images im = loo ? jacquard_fold(set) : render(training_sets().at(set).classes, out);
    clock.lap("render_and_describe");
    const Patches train = balanced_sample(set, im.train);
    const Patches test = scored_patches(im);
    Json maps = Json::object(), jacquard_maps = Json::object();
    const std::vector<std::size_t> shown = shown_views(im);
    if (loo || i == 0) write_view_images(im, shown, out);
    for (const auto& name : o_.models) {
      const Model& model = models().at(name);
      const Eigen::MatrixXd x = design(im.train, train, model);
      const Fitted f = fit(model, x, train.y, set);
      const std::vector<double> score = test_scores(model, f, im, test);
      clock.lap("fit_" + name);
      const Repeatability rep = repeatability(
          name,
          [&](std::size_t k, int l) {
            return probability_map(l < 0 ? im.repeat[k].f : im.repeat[k].degraded[l], model, f);
          },
          im.repeat, maps);
      for (const std::size_t m : shown) add_view_map(name, model, f, im, m, jacquard_maps);
      Row r = scored_row(name, score, test, rep, !im.repeat.empty(), out);
      r["dim"] = static_cast<std::int64_t>(x.cols());
      r["train_patches"] = static_cast<std::int64_t>(x.rows());
      r["svm_c"] = f.c;
      r["svm_gamma"] = f.gamma;
      r["svm_cv_accuracy"] = f.cv_accuracy;
      if (model.svm) r["svm_platt_inverted"] = static_cast<std::int64_t>(f.platt_inverted);
      out.rows.push_back(r.cells());
    }
    if (external_) {  // one more model: its p(grasp) of every patch, from files
      const OutsideMaps pm = read_outside(external_->predictions / trial_unit(i), im);
      std::vector<double> score;
      for (const auto& [m, q] : test.at) score.push_back(pm.test[m][q]);
      Json unused;  // the map figures show the built-in models
      const Repeatability rep = repeatability(
          external_->name,
          [&](std::size_t k, int l) {
            const ImageFeatures& f = l < 0 ? im.repeat[k].f : im.repeat[k].degraded[l];
            std::vector<double> map = pm.repeat[k][static_cast<std::size_t>(l + 1)];
            for (std::size_t q = 0; q < map.size(); ++q)
              if (f.label[q] < 0) map[q] = NAN;  // scored patches only, as the models' maps
            return map;
          },
          im.repeat, unused);
      out.rows.push_back(
          scored_row(external_->name, score, test, rep, !im.repeat.empty(), out).cells());
      clock.lap(external_->name);
    }
    if (!maps.empty())
      out.artifacts["example/maps_" + set + ".json"] =
          Json{{"training_set", set}, {"images", maps}}.dump() + "\n";
    if (!jacquard_maps.empty())
      out.artifacts["example/view_maps_" + set + ".json"] =
          Json{{"training_set", set}, {"images", jacquard_maps}}.dump() + "\n";
    return out;
  }

  // ---- outside methods: a unit is a trial (a training set, or a held-out object)
  std::vector<harness::ExportUnit> export_units() const override { return trial_units(); }
  harness::UnitFiles export_files(std::size_t i) const override {
    Renderings r;
    const Images im = images_of(i, &r);
    harness::UnitFiles files;
    files["grid.json"] = "{\"patch_px\": " + std::to_string(o_.shape_context.patch_px) + "}\n";
    std::string labels = "image,w,v,label\n";
    for (std::size_t k = 0; k < r.train.size(); ++k) {
      const std::string stem = "train/" + r.train_names[k];
      files[stem + ".png"] = io::png_bytes(r.train[k].image);
      files[stem + "_mask.png"] = io::png_bytes(r.train[k].object);
      files[stem + "_grasp.png"] = io::png_bytes(r.train[k].grasp);
      const ImageFeatures& f = im.train[k];
      for (std::size_t q = 0; q < patch_count(f); ++q)
        if (f.label[q] >= 0)
          labels.append(r.train_names[k])
              .append(",")
              .append(patch_at(f, q))
              .append(",")
              .append(std::to_string(f.label[q]))
              .append("\n");
    }
    files["train/labels.csv"] = labels;
    std::string test = "image,w,v\n";
    for (std::size_t k = 0; k < r.test.size(); ++k) {
      files["test/" + r.test_names[k] + ".png"] = io::png_bytes(r.test[k].image);
      files["test/" + r.test_names[k] + "_mask.png"] = io::png_bytes(r.test[k].object);
      for (std::size_t q = 0; q < patch_count(im.test[k]); ++q)
        test.append(r.test_names[k]).append(",").append(patch_at(im.test[k], q)).append("\n");
    }
    files["test/patches.csv"] = test;
    return files;
  }
  /// The repeatability images, the same in every trial: shared/repeat/.
  harness::UnitFiles shared_files() const override {
    harness::UnitFiles files;
    if (leave_one_out(o_) || o_.repeat_images_per_class == 0) return files;
    Images im;
    TrialOutput scratch;
    Renderings r;
    add_repeat_images({}, im, scratch, &r);
    std::string repeat = "image,mask,w,v\n";
    for (std::size_t k = 0; k < r.repeat.size(); ++k) {
      const std::string stem = "repeat/" + r.repeat_names[k];
      files[stem + ".png"] = io::png_bytes(r.repeat[k].image);
      files[stem + "_mask.png"] = io::png_bytes(r.repeat[k].object);
      for (std::size_t l = 0; l < o_.robust_levels.size(); ++l)
        files[stem + "_mask_" + o_.robust_levels[l] + ".png"] = io::png_bytes(r.repeat_masks[k][l]);
      for (std::size_t l = 0; l <= o_.robust_levels.size(); ++l) {
        const std::string mask = l == 0 ? std::string("true") : o_.robust_levels[l - 1];
        for (std::size_t q = 0; q < patch_count(im.repeat[k].f); ++q)
          repeat.append(r.repeat_names[k])
              .append(",")
              .append(mask)
              .append(",")
              .append(patch_at(im.repeat[k].f, q))
              .append("\n");
      }
    }
    files["repeat/patches.csv"] = repeat;
    return files;
  }
  /// A built-in model's p(grasp) of every patch (0.5 where a patch is not scored).
  harness::UnitFiles method_predictions(std::size_t i, const std::string& method) const override {
    harness::require_method(method, o_.models, "a model of shape-context");
    const Images im = images_of(i, nullptr);
    const Model& model = models().at(method);
    const Patches train = balanced_sample(set_of(i), im.train);
    const Patches test = scored_patches(im);
    const Fitted f = fit(model, design(im.train, train, model), train.y, set_of(i));
    const std::vector<double> score = test_scores(model, f, im, test);
    std::vector<std::vector<double>> maps;
    for (const auto& img : im.test) maps.emplace_back(patch_count(img), 0.5);
    for (std::size_t k = 0; k < test.at.size(); ++k)
      maps[test.at[k].first][test.at[k].second] = score[k];
    harness::UnitFiles files{{"test.csv", p_grasp_csv(maps)}};
    if (im.repeat.empty()) return files;
    std::vector<std::vector<double>> repeat;
    for (const auto& ri : im.repeat)
      for (int l = -1; l < static_cast<int>(o_.robust_levels.size()); ++l) {
        std::vector<double> map = probability_map(l < 0 ? ri.f : ri.degraded[l], model, f);
        for (double& v : map)
          if (std::isnan(v)) v = 0.5;
        repeat.push_back(std::move(map));
      }
    files["repeat.csv"] = p_grasp_csv(repeat);
    return files;
  }
  std::vector<std::string> check_predictions(std::size_t i,
                                             const std::filesystem::path& dir) const override {
    const Layout l = layout(i);
    (void)harness::read_prediction_column(dir / "test.csv", "p_grasp", l.test_patches, 0, 1);
    if (l.repeat_patches == 0) return {"test.csv"};
    (void)harness::read_prediction_column(dir / "repeat.csv", "p_grasp", l.repeat_patches, 0, 1);
    return {"test.csv", "repeat.csv"};
  }

 private:
  // The patches of trial i's test images and repeatability maps (every patch of every image,
  // under every mask), from the image sizes alone: score checks them before any trial runs.
  struct Layout {
    std::size_t test_patches = 0, repeat_patches = 0;
  };
  Layout layout(std::size_t i) const {
    const int pp = o_.shape_context.patch_px;
    auto patches = [pp](int width, int height) {
      return static_cast<std::size_t>(width / pp) * static_cast<std::size_t>(height / pp);
    };
    const synth::GraspImageParams gp;
    const std::size_t synthetic = patches(gp.intrinsics.width, gp.intrinsics.height);
    Layout l;
    if (leave_one_out(o_)) {
      for (const auto& v : jacquard_)
        if (object_of(v.name) == objects_[i])
          l.test_patches += patches(v.image.width, v.image.height);
      return l;
    }
    const auto& classes = training_sets().at(o_.training_sets[i]).classes;
    if (jacquard_.empty())
      l.test_patches = classes.size() * static_cast<std::size_t>(o_.test_per_class) * synthetic;
    for (const auto& v : jacquard_) l.test_patches += patches(v.image.width, v.image.height);
    l.repeat_patches = synth::grasp_class_names().size() *
                       static_cast<std::size_t>(o_.repeat_images_per_class) *
                       (1 + o_.robust_levels.size()) * synthetic;
    return l;
  }

  // An outside method's maps of a trial: per test image, and per repeatability image and mask
  // (the true one first), p(grasp) of every patch.
  struct OutsideMaps {
    std::vector<std::vector<double>> test;
    std::vector<std::vector<std::vector<double>>> repeat;
  };
  OutsideMaps read_outside(const std::filesystem::path& dir, const Images& im) const {
    std::size_t n_test = 0, n_repeat = 0;
    for (const auto& img : im.test) n_test += patch_count(img);
    for (const auto& ri : im.repeat) n_repeat += patch_count(ri.f) * (1 + ri.degraded.size());
    OutsideMaps pm;
    const std::vector<double> test =
        harness::read_prediction_column(dir / "test.csv", "p_grasp", n_test, 0, 1);
    std::size_t at = 0;
    for (const auto& img : im.test) {
      pm.test.emplace_back(test.begin() + static_cast<std::ptrdiff_t>(at),
                           test.begin() + static_cast<std::ptrdiff_t>(at + patch_count(img)));
      at += patch_count(img);
    }
    if (im.repeat.empty()) return pm;
    const std::vector<double> repeat =
        harness::read_prediction_column(dir / "repeat.csv", "p_grasp", n_repeat, 0, 1);
    at = 0;
    for (const auto& ri : im.repeat) {
      pm.repeat.emplace_back();
      for (std::size_t l = 0; l <= ri.degraded.size(); ++l) {
        pm.repeat.back().emplace_back(
            repeat.begin() + static_cast<std::ptrdiff_t>(at),
            repeat.begin() + static_cast<std::ptrdiff_t>(at + patch_count(ri.f)));
        at += patch_count(ri.f);
      }
    }
    return pm;
  }

  // "w,v" of patch q of an image.
  static std::string patch_at(const ImageFeatures& f, std::size_t q) {
    const auto cols = static_cast<std::size_t>(f.sc.cols);
    return std::to_string(q % cols) + "," + std::to_string(q / cols);
  }

  static std::string p_grasp_csv(const std::vector<std::vector<double>>& maps) {
    std::vector<double> all;
    for (const auto& m : maps) all.insert(all.end(), m.begin(), m.end());
    return harness::csv_columns({"p_grasp"}, {all});
  }

  // Trial i's images: the training set's renderings, or the held-out object's fold.
  Images images_of(std::size_t i, Renderings* keep) const {
    if (leave_one_out(o_)) return jacquard_fold(objects_[i], keep);
    TrialOutput scratch;
    return render(training_sets().at(o_.training_sets[i]).classes, scratch, keep);
  }

  // Every test patch the models are scored on (it shows the object), with its label.
  static Patches scored_patches(const Images& im) {
    Patches test;
    for (std::size_t m = 0; m < im.test.size(); ++m)
      for (std::size_t q = 0; q < im.test[m].label.size(); ++q)
        if (im.test[m].label[q] >= 0) {
          test.at.emplace_back(m, q);
          test.y.push_back(im.test[m].label[q]);
          test.positives += im.test[m].label[q];
        }
    return test;
  }

  // A fitted model's p(grasp) of each test patch.
  std::vector<double> test_scores(const Model& model, const Fitted& f, const Images& im,
                                  const Patches& test) const {
    Eigen::MatrixXd xt = design(im.test, test, model);
    xt = (xt.rowwise() - f.mean).array().rowwise() / f.sd.array();
    std::vector<double> score(static_cast<std::size_t>(xt.rows()));
    for (Eigen::Index r = 0; r < xt.rows(); ++r)
      score[static_cast<std::size_t>(r)] = f.probability(xt.row(r).transpose());
    return score;
  }

  // A model's row from its test scores and repeatability (and its ROC curve, to out.curves).
  Row scored_row(const std::string& name, const std::vector<double>& score, const Patches& test,
                 const Repeatability& rep, bool measured, TrialOutput& out) const {
    const auto [acc, threshold] = best_accuracy(score, test.y, test.positives);
    Row r = row();
    r["model"] = name;
    r["test_patches"] = static_cast<std::int64_t>(score.size());
    r["test_positives"] = test.positives;
    r["auc"] = number_cell(auc(score, test.y));
    r["best_accuracy"] = number_cell(acc);
    r["best_threshold"] = number_cell(threshold);
    const double n_test = static_cast<double>(test.y.size());
    if (n_test > 0)
      r["majority_accuracy"] =
          std::max(test.positives / n_test, (n_test - test.positives) / n_test);
    r["best_balanced_accuracy"] =
        number_cell(best_balanced_accuracy(score, test.y, test.positives));
    set_repeatability(r, rep, measured);
    for (const auto& pt : roc_curve(score, test.y)) {
      Row c = curve_row();
      c["model"] = name;
      c["fpr"] = number_cell(pt.fpr);
      c["tpr"] = number_cell(pt.tpr);
      out.curves.push_back(c.cells());
    }
    return r;
  }

  // The test images of the Jacquard map figure: the first eval.map_jacquard_views views of
  // each object among the trial's test views.
  std::vector<std::size_t> shown_views(const Images& im) const {
    std::vector<std::size_t> shown;
    std::map<std::string, int> per_object;
    for (std::size_t m = 0; m < im.test_views.size(); ++m)
      if (per_object[object_of(jacquard_[im.test_views[m]].name)]++ < o_.map_test_views)
        shown.push_back(m);
    return shown;
  }

  // Each shown view as a half-size picture, example/views/<view>.ppm: written by the first
  // trial that tests it (transfer: trial 0, for every training set; leave one object out: the
  // object's own trial).
  void write_view_images(const Images& im, const std::vector<std::size_t>& shown,
                         TrialOutput& out) const {
    for (const std::size_t m : shown) {
      const io::LabelledImage& li = jacquard_[im.test_views[m]];
      out.artifacts["example/views/" + li.name + ".ppm"] =
          half_size_ppm(li.image, Mask(li.image.width, li.image.height, 0));
    }
  }

  // One model's probability map of test view m, its best points and the view's grasp points
  // (the rectangles' centres) for the Jacquard map figure.
  void add_view_map(const std::string& name, const Model& model, const Fitted& f, const Images& im,
                    std::size_t m, Json& maps) const {
    const io::LabelledImage& li = jacquard_[im.test_views[m]];
    const ImageFeatures& img = im.test[m];
    const std::vector<double> map = probability_map(img, model, f);
    const int cols = img.sc.cols, rows = img.sc.rows, pp = o_.shape_context.patch_px;
    Json top = Json::array(), pm = Json::array(), truth = Json::array();
    for (const auto q :
         grasp::best_maxima(map, cols, rows, static_cast<std::size_t>(o_.repeat_points)))
      top.push_back({(static_cast<double>(q % static_cast<std::size_t>(cols)) + 0.5) * pp,
                     (static_cast<double>(q / static_cast<std::size_t>(cols)) + 0.5) * pp});
    for (double v : map) pm.push_back(std::isnan(v) ? Json(nullptr) : Json(v));
    for (const auto& g : li.grasps) truth.push_back({g.centre.x(), g.centre.y()});
    Json& entry = maps[li.name];
    entry["class"] = "view " + li.name.substr(0, li.name.find('_'));
    entry["image"] = "example/views/" + li.name + ".ppm";
    entry["cols"] = cols;
    entry["rows"] = rows;
    entry["patch_px"] = pp;
    entry["truth"] = truth;
    entry["models"][name] = {{"p", pm}, {"top", top}};
  }

  // Recorded view k (Jacquard or Cornell) described as a test image: its own seed, whatever
  // the protocol.
  ImageFeatures view_features(std::size_t k) const {
    Rng rng = Rng::derive(seed_, "shape-context/jacquard", k);
    return features_of(jacquard_rendering(jacquard_[k], o_.jacquard_label), o_, rng,
                       o_.jacquard_label == JacquardLabel::kCentres);
  }

  // Leave one object out: the Jacquard views of every other object for training, its own for
  // testing (each view described as in the transfer protocol).
  Images jacquard_fold(const std::string& held_out, Renderings* keep = nullptr) const {
    Images im;
    for (std::size_t k = 0; k < jacquard_.size(); ++k) {
      ImageFeatures f = view_features(k);
      const bool test = object_of(jacquard_[k].name) == held_out;
      (test ? im.test : im.train).push_back(std::move(f));
      if (test) im.test_views.push_back(k);
      if (!keep) continue;
      (test ? keep->test : keep->train)
          .push_back(jacquard_rendering(jacquard_[k], o_.jacquard_label));
      (test ? keep->test_names : keep->train_names).push_back(jacquard_[k].name);
    }
    return im;
  }

  // The training and test images of the set's classes (image k of a class is the same in every
  // training set: its own seed; test images come from a separate stream), and the
  // repeatability images of every class.
  Images render(const std::vector<std::string>& classes, TrialOutput& out,
                Renderings* keep = nullptr) const {
    const synth::GraspImageParams gp;
    auto images = [&](const std::string& split, int per_class, std::vector<synth::Rendering>* kept,
                      std::vector<std::string>* names) {
      std::vector<ImageFeatures> v;
      for (const auto& c : classes)
        for (int k = 0; k < per_class; ++k) {
          Rng rng =
              Rng::derive(seed_, "shape-context/" + split + "/" + c, static_cast<std::uint64_t>(k));
          const synth::Rendering r = synth::random_grasp_image(synth::grasp_class(c), gp, rng);
          v.push_back(features_of(r, o_, rng));
          if (!kept) continue;
          kept->push_back(r);
          names->push_back(c + "_" + std::to_string(k));
        }
      return v;
    };
    Images im;
    im.train = images("train", o_.train_per_class, keep ? &keep->train : nullptr,
                      keep ? &keep->train_names : nullptr);
    if (jacquard_.empty()) {
      im.test = images("test", o_.test_per_class, keep ? &keep->test : nullptr,
                       keep ? &keep->test_names : nullptr);
    } else {
      for (std::size_t k = 0; k < jacquard_.size(); ++k) {
        im.test.push_back(view_features(k));
        im.test_views.push_back(k);
        if (!keep) continue;
        keep->test.push_back(jacquard_rendering(jacquard_[k], o_.jacquard_label));
        keep->test_names.push_back(jacquard_[k].name);
      }
    }
    add_repeat_images(classes, im, out, keep);
    return im;
  }

  // The repeatability images of every class (the same in every trial: their own seeds), with
  // their degraded masks; `classes` are the trial's trained ones.
  void add_repeat_images(const std::vector<std::string>& classes, Images& im, TrialOutput& out,
                         Renderings* keep) const {
    for (const auto& c : synth::grasp_class_names())
      for (int k = 0; k < o_.repeat_images_per_class; ++k) {
        Rng rng = Rng::derive(seed_, "shape-context/repeat/" + c, static_cast<std::uint64_t>(k));
        const synth::Rendering r =
            synth::random_grasp_image(synth::grasp_class(c), synth::GraspImageParams(), rng);
        RepeatImage ri;
        ri.f = features_of(r, o_, rng);
        if (keep) {
          keep->repeat.push_back(r);
          keep->repeat_names.push_back(c + "_" + std::to_string(k));
          keep->repeat_masks.emplace_back();
        }
        for (const auto& level : o_.robust_levels) {
          synth::Rendering d = r;
          d.object = degraded(r.object, level, o_.robust_dilate_px, rng);
          ri.degraded.push_back(features_of(d, o_, rng));
          if (keep) keep->repeat_masks.back().push_back(d.object);
        }
        ri.grasp = r.grasp;
        ri.labels = grasp::grasp_labels(r.grasp);
        ri.trained = std::find(classes.begin(), classes.end(), c) != classes.end();
        ri.cls = c;
        ri.index = k;
        if (k < o_.map_images_per_class)
          out.artifacts["example/images/" + c + "_" + std::to_string(k) + ".ppm"] =
              half_size_ppm(r.image, r.grasp);
        im.repeat.push_back(std::move(ri));
      }
  }

  // Trial i's training set (leave one object out: the held-out object). The training sample and
  // the SVMs' seeds are keyed by it, not by its place in the config, so a set draws the same
  // sample and folds whichever other sets run beside it.
  const std::string& set_of(std::size_t i) const {
    return leave_one_out(o_) ? objects_[i] : o_.training_sets[i];
  }

  // Balanced training sample: up to max positives per image, negatives_per_positive as many
  // negatives (uniformly among the image's scored negatives).
  Patches balanced_sample(const std::string& set, const std::vector<ImageFeatures>& train) const {
    Rng rng = Rng::derive(seed_, "shape-context/sample/" + set, 0);
    Patches p;
    for (std::size_t m = 0; m < train.size(); ++m) {
      std::vector<std::size_t> pos, neg;
      for (std::size_t q = 0; q < train[m].label.size(); ++q) {
        if (train[m].label[q] == 1) pos.push_back(q);
        if (train[m].label[q] == 0) neg.push_back(q);
      }
      auto take = [&](std::vector<std::size_t> v, std::size_t n, int label) {
        for (std::size_t k = 0; k < std::min(n, v.size()); ++k) {
          std::swap(v[k], v[k + rng.uniform_index(v.size() - k)]);
          p.at.emplace_back(m, v[k]);
          p.y.push_back(label);
        }
      };
      const std::size_t np =
          std::min(static_cast<std::size_t>(o_.patches.max_positives_per_image), pos.size());
      take(pos, np, 1);
      take(neg, np * static_cast<std::size_t>(o_.patches.negatives_per_positive), 0);
    }
    return p;
  }

  // Standardise with the training statistics (constant features left at 0), then logistic
  // regression, or an SVM with C and gamma from the cross-validated grid search.
  Fitted fit(const Model& model, Eigen::MatrixXd x, const std::vector<int>& y,
             const std::string& set) const {
    Fitted f;
    f.mean = x.colwise().mean();
    f.sd = ((x.rowwise() - f.mean).array().square().colwise().sum() /
            std::max<Eigen::Index>(1, x.rows() - 1))
               .sqrt();
    for (Eigen::Index c = 0; c < f.sd.size(); ++c)
      if (!(f.sd(c) > 0)) f.sd(c) = 1;
    x = (x.rowwise() - f.mean).array().rowwise() / f.sd.array();
    f.use_svm = model.svm;
    if (!model.svm) {
      f.logistic = grasp::fit_logistic(x, y, o_.logistic);
      return f;
    }
    learn::SvmGridParams g = o_.svm;
    g.seed = Rng::derive(seed_, "shape-context/svm/" + set, 0).next_u64();
    const learn::SvmGridResult best = learn::grid_search_svm(x, y, g);
    f.svm = learn::train_svm(x, y, {.c = best.c, .gamma = best.gamma, .seed = g.seed});
    f.platt_inverted = f.svm.platt_slope() > 0;
    f.c = number_cell(best.c), f.gamma = number_cell(best.gamma);
    f.cv_accuracy = number_cell(best.accuracy);
    return f;
  }

  // The model's probability map of an image (NaN where a patch is not scored).
  std::vector<double> probability_map(const ImageFeatures& img, const Model& model,
                                      const Fitted& f) const {
    std::vector<double> map(img.label.size(), NAN), row;
    for (std::size_t q = 0; q < map.size(); ++q) {
      if (img.label[q] < 0) continue;
      row.clear();
      append_row(img, q, model.shape_context, model.filter_bank, &row);
      Eigen::VectorXd v =
          Eigen::Map<const Eigen::VectorXd>(row.data(), static_cast<Eigen::Index>(row.size()));
      v = (v.transpose() - f.mean).array() / f.sd.array();
      map[q] = f.probability(v);
    }
    return map;
  }

  // The best local maxima of each repeatability image's probability map scored against its
  // grasp labels; the robustness of those points: the mean over an image's best points under a
  // degraded mask of the distance to the nearest best point under the true mask, in patches,
  // over K = the image diagonal in patches, averaged over the images. The first
  // eval.map_images_per_class images of each class go to the probability-map figure.
  Repeatability repeatability(const std::string& name, const MapOf& map_of,
                              const std::vector<RepeatImage>& repeat, Json& maps) const {
    Repeatability rep;
    rep.deviation.assign(o_.robust_levels.size(), 0.0);
    rep.images.assign(o_.robust_levels.size(), 0);
    const auto n_points = static_cast<std::size_t>(o_.repeat_points);
    const int pp = o_.shape_context.patch_px;
    for (std::size_t k = 0; k < repeat.size(); ++k) {
      const RepeatImage& ri = repeat[k];
      const std::vector<double> map = map_of(k, -1);
      const int cols = ri.f.sc.cols, rows = ri.f.sc.rows;
      const auto reference = grasp::best_maxima(map, cols, rows, n_points);
      for (std::size_t l = 0; l < o_.robust_levels.size(); ++l) {
        const auto found = grasp::best_maxima(map_of(k, static_cast<int>(l)), cols, rows, n_points);
        if (reference.empty() || found.empty()) continue;
        double sum = 0;
        for (const auto a : found) {
          double best = INFINITY;
          for (const auto b : reference)
            best = std::min(best, std::hypot(double(a % cols) - double(b % cols),
                                             double(a / cols) - double(b / cols)));
          sum += best / std::hypot(cols, rows);
        }
        rep.deviation[l] += sum / static_cast<double>(found.size());
        ++rep.images[l];
      }
      const bool shown = ri.index < o_.map_images_per_class;
      Json top = Json::array();
      for (const auto q : reference) {
        const Eigen::Vector2d centre(
            (static_cast<double>(q % static_cast<std::size_t>(cols)) + 0.5) * pp,
            (static_cast<double>(q / static_cast<std::size_t>(cols)) + 0.5) * pp);
        if (shown) top.push_back({centre.x(), centre.y()});
        const double term = grasp::repeat_term(centre, ri.grasp, ri.labels);
        rep.h += term;
        (ri.trained ? rep.h_trained : rep.h_untrained) += term;
        ++rep.points;
      }
      if (!shown) continue;
      Json pm = Json::array();
      for (double v : map) pm.push_back(std::isnan(v) ? Json(nullptr) : Json(v));
      Json& entry = maps[ri.cls + "_" + std::to_string(ri.index)];
      entry["class"] = ri.cls;
      entry["image"] = "example/images/" + ri.cls + "_" + std::to_string(ri.index) + ".ppm";
      entry["cols"] = cols;
      entry["rows"] = rows;
      entry["patch_px"] = pp;
      entry["models"][name] = {{"p", pm}, {"top", top}};
    }
    return rep;
  }

  static void set_repeatability(Row& r, const Repeatability& rep, bool measured) {
    if (measured) {
      r["repeat_h"] = number_cell(rep.h);
      r["repeat_h_trained"] = number_cell(rep.h_trained);
      r["repeat_h_untrained"] = number_cell(rep.h_untrained);
    }
    r["repeat_points"] = rep.points;
    if (rep.points) r["repeat_h_per_point"] = number_cell(rep.h / static_cast<double>(rep.points));
    for (std::size_t l = 0; l < rep.deviation.size(); ++l)
      if (rep.images[l])
        r["robust_" + std::to_string(l + 1)] = number_cell(rep.deviation[l] / rep.images[l]);
  }

  Options o_;
  std::uint64_t seed_;
  std::vector<io::LabelledImage> jacquard_;  // the test images with images.test: jacquard
  std::vector<std::string> objects_;         // their objects (leave one object out's trials)
  std::optional<harness::ExternalMethod> external_;
};

// The Cornell images under `dir` with their object masks (the dataset ships none): the region
// the white backdrop encloses. DataError naming the image when there is none.
std::vector<io::LabelledImage> cornell_views(const std::filesystem::path& dir) {
  std::vector<io::LabelledImage> views = io::load_cornell_dir(dir);
  for (auto& v : views) {
    v.mask = grasp::object_on_backdrop(v.image);
    std::size_t n = 0;
    for (auto q : v.mask.data) n += q;
    if (n == 0)
      throw DataError(v.name + "r.png in " + dir.string() +
                      ": no object found on the backdrop (no dark region the bright board "
                      "encloses)");
  }
  return views;
}

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  std::vector<io::LabelledImage> jacquard;
  if (o.test_images == TestImages::kJacquard)
    jacquard = io::load_jacquard(recorded::resolve_path(o.jacquard_dir, "jacquard.dir", env, p));
  if (o.test_images == TestImages::kCornell)
    jacquard = cornell_views(recorded::resolve_path(o.cornell_dir, "cornell.dir", env, p));
  if (leave_one_out(o) && objects_of(jacquard).size() < 2)
    p.fail("jacquard.protocol",
           "leave_one_object_out needs views of at least 2 objects in " + o.jacquard_dir);
  return std::make_unique<ScPlan>(o, env, std::move(jacquard));
}

}  // namespace tabletop::studies::shape_context
