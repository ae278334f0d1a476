// Study 7 (thesis sec. 7.4): grasping points from global shape against local appearance. A trial
// is one training set: synthetic labelled images of its classes (training and test images drawn
// separately), per-patch shape-context and filter-bank descriptors, the four models (SCOrigSVM,
// SCSVM, OrigSVM, OrigLog) trained on balanced patch samples, and each scored on every test
// patch that shows the object: ROC, AUC and the best accuracy over thresholds.
//
// Also the repeatability score (the best local maxima of each model's probability map on images
// of all 8 classes), the robustness of those points to degraded masks, and, with
// `test_images: jacquard`, the test on the Jacquard sample.
#include "tabletop/studies/shape_context.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "study_util.hpp"
#include "table_query.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/grasp/filter_bank.hpp"
#include "tabletop/grasp/logistic.hpp"
#include "tabletop/grasp/repeatability.hpp"
#include "tabletop/grasp/shape_context.hpp"
#include "tabletop/grasp/svm.hpp"
#include "tabletop/io/grasp_images.hpp"
#include "tabletop/synth/grasp_images.hpp"

namespace tabletop::studies {
namespace {

using detail::distinct_values;
using detail::metric_values;
using grasp::best_maxima;
using grasp::grasp_labels;
using grasp::GraspLabel;
using grasp::repeat_term;
using Json = nlohmann::ordered_json;
using detail::Clock;
using detail::seconds_since;

// The thesis's four training sets.
const std::vector<std::pair<std::string, std::vector<std::string>>> kTrainingSets{
    {"pencils", {"pencil"}},
    {"mugs_cups", {"mug", "cup"}},
    {"pencils_erasers_martini", {"pencil", "eraser", "martini_glass"}},
    {"pencils_mugs", {"pencil", "mug"}}};
const std::vector<std::string> kModels{"SCOrigSVM", "SCSVM", "OrigSVM", "OrigLog"};

ParamSchema sc_schema() {
  ParamSchema s;
  std::vector<std::string> sets;
  for (const auto& [name, classes] : kTrainingSets) sets.push_back(name);
  s.add_choice_list("training_sets", sets, sets,
                    "The thesis's training sets: pencils; mugs and cups; pencils, erasers and "
                    "martini glasses; pencils and mugs.");
  s.add_choice_list("models", kModels, kModels,
                    "SCOrigSVM (both features, SVM), SCSVM (shape context, SVM), OrigSVM (filter "
                    "bank, SVM), OrigLog (filter bank, logistic regression).");
  s.add_int("images.train_per_class", 20, 1, 100000, "Synthetic training images per class.");
  s.add_choice("test_images", "synthetic", {"synthetic", "jacquard"},
               "Test on synthetic images of the training set's classes, or on the Jacquard "
               "sample (other objects: generalisation).");
  s.add_int("images.test_per_class", 10, 1, 100000, "Synthetic test images per class.")
      .only_if("test_images", "synthetic");
  s.add_string("jacquard.dir", "grasp_images/jacquard",
               "Jacquard views (*_RGB.png, *_mask.png, *_grasps.txt); relative paths are under "
               "the data root. A patch is positive when enough of it lies in a grasp rectangle "
               "on the object.")
      .only_if("test_images", "jacquard");
  s.add_double("patches.positive_fraction", 0.3, 0.01, 1.0,
               "A patch is positive when at least this fraction of its pixels is grasp region.");
  s.add_double("patches.object_fraction", 0.1, 0.0, 1.0,
               "Patches with at least this fraction of object pixels are scored (and sampled).");
  s.add_int("patches.negatives_per_positive", 1, 1, 100,
            "Training negatives sampled per positive (balanced training sets).");
  s.add_int("patches.max_positives_per_image", 30, 1, 10000,
            "At most this many positive training patches per image (uniformly sampled).");
  s.add_int("shape_context.samples", 300, 10, 5000, "Contour points N.");
  s.add_int("shape_context.angle_bins", 12, 1, 72, "Angle bins of the log-polar histogram.");
  s.add_int("shape_context.radius_bins", 5, 1, 20, "Log-radius bins.");
  s.add_int("patch_px", 10, 2, 100, "Patch edge [px].");
  s.add_int_list("window_radii", {0, 1, 2}, 0, 20,
                 "The three scales: windows of (2k+1) x (2k+1) patches around each patch.");
  s.add_double_list("svm.log2_c", {-3, -1, 1, 3, 5, 7}, -20, 20,
                    "Grid of log2 C for the SVMs' cross-validated search.");
  s.add_double_list("svm.log2_gamma", {-11, -9, -7, -5, -3}, -30, 10,
                    "Grid of log2 gamma (gamma = 1 / (2 sigma^2), standardised features).");
  s.add_int("svm.folds", 5, 2, 20, "Cross-validation folds of the grid search.");
  s.add_double("logistic.c", 1.0, 1e-6, 1e6, "Inverse L2 strength of the logistic regression.");
  s.add_int("repeat.images_per_class", 10, 0, 10000,
            "Repeatability images per class, all 8 classes (trained or not); 0: skip.");
  s.add_int("repeat.points", 10, 1, 1000, "Best grasping points (local maxima) per image.");
  s.add_choice_list("robust.levels", {"dilated", "ragged", "box"}, {"dilated", "ragged", "box"},
                    "Degraded segmentations for the robustness test, in decreasing quality (at "
                    "most 3; results in robust_1..3): the mask dilated, eroded with a ragged "
                    "outline, the bounding box.");
  s.add_int("robust.dilate_px", 8, 1, 100, "Dilation of the `dilated` mask [px].");
  s.add_int("eval.map_images_per_class", 1, 0, 100,
            "Repeatability images per class shown in the probability-map figures (0: none).");
  return s;
}

struct ImageFeatures {
  grasp::PatchFeatures sc, fb;
  std::vector<int> label;  // per patch: 1 positive, 0 negative, -1 not scored
};

ImageFeatures features_of(const synth::Rendering& r, const Params& p, Rng& rng) {
  grasp::ShapeContextParams scp;
  scp.samples = static_cast<int>(p.get_int("shape_context.samples"));
  scp.angle_bins = static_cast<int>(p.get_int("shape_context.angle_bins"));
  scp.radius_bins = static_cast<int>(p.get_int("shape_context.radius_bins"));
  scp.patch_px = static_cast<int>(p.get_int("patch_px"));
  scp.window_radii.clear();
  for (auto k : p.get_int_list("window_radii")) scp.window_radii.push_back(static_cast<int>(k));
  grasp::FilterBankParams fbp;
  fbp.patch_px = scp.patch_px;
  fbp.window_radii = scp.window_radii;
  ImageFeatures f;
  const auto pts = grasp::object_contour(r.image, r.object, scp, rng);
  const auto hist = grasp::shape_context_histograms(pts, scp);
  f.sc = grasp::shape_context_patches(pts, hist, r.image.width, r.image.height, scp);
  f.fb = grasp::filter_bank_patches(r.image, fbp);
  const double pos = p.get_double("patches.positive_fraction");
  const double obj = p.get_double("patches.object_fraction");
  const int pp = scp.patch_px;
  f.label.assign(static_cast<std::size_t>(f.sc.cols) * f.sc.rows, -1);
  for (int pr = 0; pr < f.sc.rows; ++pr)
    for (int pc = 0; pc < f.sc.cols; ++pc) {
      int o = 0, g = 0;
      for (int y = pr * pp; y < (pr + 1) * pp; ++y)
        for (int x = pc * pp; x < (pc + 1) * pp; ++x) o += r.object.at(x, y), g += r.grasp.at(x, y);
      const double n = pp * pp;
      if (o / n < obj && g == 0) continue;
      f.label[static_cast<std::size_t>(pr) * f.sc.cols + pc] = g / n >= pos ? 1 : 0;
    }
  return f;
}

// Feature row of a patch for a model: shape context, filter bank, or both.
void append_row(const ImageFeatures& f, std::size_t patch, bool sc, bool fb,
                std::vector<double>* out) {
  if (sc)
    for (int k = 0; k < f.sc.dim; ++k)
      out->push_back(f.sc.data[patch * static_cast<std::size_t>(f.sc.dim) + k]);
  if (fb)
    for (int k = 0; k < f.fb.dim; ++k)
      out->push_back(f.fb.data[patch * static_cast<std::size_t>(f.fb.dim) + k]);
}

// Square (Chebyshev) dilation of a mask by r pixels: separable running maxima.
Mask dilated(const Mask& m, int r) {
  Mask tmp(m.width, m.height, 0), out(m.width, m.height, 0);
  for (int y = 0; y < m.height; ++y) {
    int last = -1000000;  // column of the last set pixel seen from the left, then from the right
    for (int x = 0; x < m.width; ++x) {
      if (m.at(x, y)) last = x;
      if (x - last <= r) tmp.at(x, y) = 1;
    }
    last = 1000000;
    for (int x = m.width - 1; x >= 0; --x) {
      if (m.at(x, y)) last = x;
      if (last - x <= r) tmp.at(x, y) = 1;
    }
  }
  for (int x = 0; x < m.width; ++x) {
    int last = -1000000;
    for (int y = 0; y < m.height; ++y) {
      if (tmp.at(x, y)) last = y;
      if (y - last <= r) out.at(x, y) = 1;
    }
    last = 1000000;
    for (int y = m.height - 1; y >= 0; --y) {
      if (tmp.at(x, y)) last = y;
      if (last - y <= r) out.at(x, y) = 1;
    }
  }
  return out;
}

Mask inverted(const Mask& m) {
  Mask out = m;
  for (auto& v : out.data) v = !v;
  return out;
}

// The segmentations of decreasing quality of the robustness test (thesis sec. 7.4.5 used zero
// disparity, a dominant plane and hue; here the true mask is degraded in three documented ways):
// "dilated" leaks `dilate_px` into the background; "ragged" is eroded by 3 px with 20% of the
// pixels in a 6 px band around its outline flipped at random; "box" is the object's bounding box.
Mask degraded(const Mask& m, const std::string& level, int dilate_px, Rng& rng) {
  if (level == "dilated") return dilated(m, dilate_px);
  if (level == "ragged") {
    Mask eroded = inverted(dilated(inverted(m), 3));
    const Mask outer = dilated(m, 3), inner = inverted(dilated(inverted(m), 6));
    for (std::size_t i = 0; i < eroded.data.size(); ++i)
      if (outer.data[i] && !inner.data[i] && rng.uniform() < 0.2) eroded.data[i] = !eroded.data[i];
    return eroded;
  }
  // box
  int x0 = m.width, x1 = -1, y0 = m.height, y1 = -1;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (m.at(x, y))
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  Mask out(m.width, m.height, 0);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) out.at(x, y) = 1;
  return out;
}

// The image at half size as binary PPM (for the probability-map figure), the grasp region
// tinted magenta so the labels show.
std::string half_size_ppm(const RgbImage& im, const Mask& grasp) {
  const int w = im.width / 2, h = im.height / 2;
  std::string out = "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool g = grasp.at(2 * x, 2 * y) != 0;
      for (int k = 0; k < 3; ++k) {
        const int v = im.rgb[im.index(2 * x, 2 * y) + static_cast<std::size_t>(k)];
        out += static_cast<char>(g ? (k == 1 ? v / 3 : (v + 255) / 2) : v);
      }
    }
  return out;
}

// A Jacquard view as a rendering: its image and mask, the grasp region the union of its grasp
// rectangles on the object.
synth::Rendering jacquard_rendering(const io::LabelledImage& li) {
  synth::Rendering r;
  r.image = li.image;
  r.object = li.mask;
  r.grasp = Mask(li.mask.width, li.mask.height, 0);
  for (const auto& g : li.grasps) {
    const Eigen::Vector2d u(std::cos(g.angle_rad), -std::sin(g.angle_rad)), v(-u.y(), u.x());
    const double reach = 0.5 * std::hypot(g.opening_px, g.jaw_px) + 1;
    const int x0 = std::max(0, static_cast<int>(g.centre.x() - reach));
    const int x1 = std::min(r.grasp.width - 1, static_cast<int>(g.centre.x() + reach));
    const int y0 = std::max(0, static_cast<int>(g.centre.y() - reach));
    const int y1 = std::min(r.grasp.height - 1, static_cast<int>(g.centre.y() + reach));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d d = Eigen::Vector2d(x, y) - g.centre;
        if (std::abs(d.dot(u)) <= 0.5 * g.opening_px && std::abs(d.dot(v)) <= 0.5 * g.jaw_px &&
            r.object.at(x, y))
          r.grasp.at(x, y) = 1;
      }
  }
  return r;
}

class ScPlan final : public StudyPlan {
 public:
  ScPlan(const Params& p, const RunEnv& env, std::vector<io::LabelledImage> jacquard)
      : p_(p),
        seed_(env.seed),
        sets_(p.get_string_list("training_sets")),
        models_(p.get_string_list("models")),
        jacquard_(std::move(jacquard)) {}
  std::size_t num_trials() const override { return sets_.size(); }
  std::vector<std::string> key_columns() const override { return {"training_set"}; }
  std::vector<Cell> trial_key(std::size_t i) const override { return {sets_[i]}; }
  std::vector<std::string> inner_key_columns() const override { return {"model"}; }
  std::vector<std::string> result_columns() const override {
    return {"dim",
            "train_patches",
            "test_patches",
            "test_positives",
            "auc",
            "best_accuracy",
            "best_threshold",
            "svm_c",
            "svm_gamma",
            "svm_cv_accuracy",
            "repeat_h",
            "repeat_h_trained",
            "repeat_h_untrained",
            "repeat_points",
            "repeat_h_per_point",
            "robust_1",
            "robust_2",
            "robust_3"};
  }
  std::vector<std::string> curve_columns() const override { return {"model", "fpr", "tpr"}; }
  std::vector<std::string> timing_columns() const override { return {"stage", "seconds"}; }
  // libsvm draws from the C library's rand() (seeded per call): one trial per process.
  bool thread_safe() const override { return false; }

  TrialOutput run_trial(std::size_t i) const override {
    TrialOutput out;
    auto t = Clock::now();
    auto lap = [&](const std::string& s) {
      out.timing_rows.push_back({s, seconds_since(t)});
      t = Clock::now();
    };
    const auto& classes =
        std::find_if(kTrainingSets.begin(), kTrainingSets.end(), [&](const auto& s) {
          return s.first == sets_[i];
        })->second;
    const synth::GraspImageParams gp;
    // Image k of a class is the same in every training set (its own seed); test images come
    // from a separate stream.
    auto images = [&](const std::string& split, int per_class) {
      std::vector<ImageFeatures> v;
      for (const auto& c : classes)
        for (int k = 0; k < per_class; ++k) {
          Rng rng =
              Rng::derive(seed_, "shape-context/" + split + "/" + c, static_cast<std::uint64_t>(k));
          const synth::Rendering r = synth::random_grasp_image(synth::grasp_class(c), gp, rng);
          v.push_back(features_of(r, p_, rng));
        }
      return v;
    };
    const auto train = images("train", static_cast<int>(p_.get_int("images.train_per_class")));
    std::vector<ImageFeatures> test;
    if (jacquard_.empty()) {
      test = images("test", static_cast<int>(p_.get_int("images.test_per_class")));
    } else {
      for (std::size_t k = 0; k < jacquard_.size(); ++k) {
        Rng rng = Rng::derive(seed_, "shape-context/jacquard", k);
        test.push_back(features_of(jacquard_rendering(jacquard_[k]), p_, rng));
      }
    }
    // Repeatability: images of every class, trained or not, with their grasp labels.
    struct RepeatImage {
      ImageFeatures f;
      Mask grasp;
      std::vector<GraspLabel> labels;
      bool trained = false;
      std::string cls;
      std::int64_t index = 0;
      std::vector<ImageFeatures> degraded;  // one per robust.levels entry
    };
    const auto levels = p_.get_string_list("robust.levels");
    std::vector<RepeatImage> repeat;
    for (const auto& c : synth::grasp_class_names())
      for (std::int64_t k = 0; k < p_.get_int("repeat.images_per_class"); ++k) {
        Rng rng = Rng::derive(seed_, "shape-context/repeat/" + c, static_cast<std::uint64_t>(k));
        const synth::Rendering r = synth::random_grasp_image(synth::grasp_class(c), gp, rng);
        RepeatImage ri;
        ri.f = features_of(r, p_, rng);
        for (const auto& level : levels) {
          synth::Rendering d = r;
          d.object =
              degraded(r.object, level, static_cast<int>(p_.get_int("robust.dilate_px")), rng);
          ri.degraded.push_back(features_of(d, p_, rng));
        }
        ri.grasp = r.grasp;
        ri.labels = grasp_labels(r.grasp);
        ri.trained = std::find(classes.begin(), classes.end(), c) != classes.end();
        ri.cls = c;
        ri.index = k;
        if (k < p_.get_int("eval.map_images_per_class"))
          out.artifacts["example/images/" + c + "_" + std::to_string(k) + ".ppm"] =
              half_size_ppm(r.image, r.grasp);
        repeat.push_back(std::move(ri));
      }
    lap("render_and_describe");

    // Balanced training sample: up to max positives per image, negatives_per_positive as many
    // negatives (uniformly among the image's scored negatives).
    Rng srng = Rng::derive(seed_, "shape-context/sample", i);
    std::vector<std::pair<std::size_t, std::size_t>> picks;  // (image, patch)
    std::vector<int> y;
    const auto max_pos = static_cast<std::size_t>(p_.get_int("patches.max_positives_per_image"));
    const auto neg_per = static_cast<std::size_t>(p_.get_int("patches.negatives_per_positive"));
    for (std::size_t m = 0; m < train.size(); ++m) {
      std::vector<std::size_t> pos, neg;
      for (std::size_t q = 0; q < train[m].label.size(); ++q) {
        if (train[m].label[q] == 1) pos.push_back(q);
        if (train[m].label[q] == 0) neg.push_back(q);
      }
      auto take = [&](std::vector<std::size_t> v, std::size_t n, int l) {
        for (std::size_t k = 0; k < std::min(n, v.size()); ++k) {
          std::swap(v[k], v[k + srng.uniform_index(v.size() - k)]);
          picks.emplace_back(m, v[k]);
          y.push_back(l);
        }
      };
      const std::size_t np = std::min(max_pos, pos.size());
      take(pos, np, 1);
      take(neg, np * neg_per, 0);
    }
    std::vector<std::pair<std::size_t, std::size_t>> tests;
    std::vector<int> yt;
    for (std::size_t m = 0; m < test.size(); ++m)
      for (std::size_t q = 0; q < test[m].label.size(); ++q)
        if (test[m].label[q] >= 0) tests.emplace_back(m, q), yt.push_back(test[m].label[q]);
    std::int64_t test_pos = 0;
    for (int l : yt) test_pos += l;

    Json maps = Json::object();
    for (const auto& model : models_) {
      const bool sc = model == "SCOrigSVM" || model == "SCSVM";
      const bool fb = model != "SCSVM";
      auto matrix = [&](const std::vector<ImageFeatures>& imgs,
                        const std::vector<std::pair<std::size_t, std::size_t>>& at) {
        std::vector<double> flat;
        for (const auto& [m, q] : at) append_row(imgs[m], q, sc, fb, &flat);
        const Eigen::Index d = at.empty() ? 0 : static_cast<Eigen::Index>(flat.size() / at.size());
        Eigen::MatrixXd x(static_cast<Eigen::Index>(at.size()), d);
        for (Eigen::Index r = 0; r < x.rows(); ++r)
          for (Eigen::Index c = 0; c < d; ++c) x(r, c) = flat[static_cast<std::size_t>(r * d + c)];
        return x;
      };
      Eigen::MatrixXd x = matrix(train, picks), xt = matrix(test, tests);
      // Standardise with the training statistics (constant features left at 0).
      const Eigen::RowVectorXd mean = x.colwise().mean();
      Eigen::RowVectorXd sd = ((x.rowwise() - mean).array().square().colwise().sum() /
                               std::max<Eigen::Index>(1, x.rows() - 1))
                                  .sqrt();
      for (Eigen::Index c = 0; c < sd.size(); ++c)
        if (!(sd(c) > 0)) sd(c) = 1;
      x = (x.rowwise() - mean).array().rowwise() / sd.array();
      xt = (xt.rowwise() - mean).array().rowwise() / sd.array();
      std::vector<double> score(static_cast<std::size_t>(xt.rows()));
      Cell c_cell, g_cell, cv_cell;
      grasp::LogisticModel logistic;
      grasp::SvmModel svm;
      const bool use_svm = model != "OrigLog";
      auto probability = [&](const Eigen::VectorXd& row) {
        return use_svm ? svm.probability(row) : logistic.probability(row);
      };
      if (!use_svm) {
        grasp::LogisticParams lp;
        lp.c = p_.get_double("logistic.c");
        logistic = grasp::fit_logistic(x, y, lp);
      } else {
        grasp::SvmGridParams g;
        g.log2_c = p_.get_double_list("svm.log2_c");
        g.log2_gamma = p_.get_double_list("svm.log2_gamma");
        g.folds = static_cast<int>(p_.get_int("svm.folds"));
        g.seed = seed_ + i;
        const grasp::SvmGridResult best = grasp::grid_search_svm(x, y, g);
        svm = grasp::train_svm(x, y, {.c = best.c, .gamma = best.gamma, .seed = seed_ + i});
        c_cell = number_cell(best.c), g_cell = number_cell(best.gamma),
        cv_cell = number_cell(best.accuracy);
      }
      for (Eigen::Index r = 0; r < xt.rows(); ++r)
        score[static_cast<std::size_t>(r)] = probability(xt.row(r).transpose());
      lap("fit_" + model);
      const auto roc = roc_curve(score, yt);
      // Best accuracy over thresholds: sweep the sorted scores.
      std::vector<std::size_t> order(score.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::sort(order.begin(), order.end(), [&](auto a, auto b) { return score[a] > score[b]; });
      const double n = static_cast<double>(score.size());
      double tp = 0, fp = 0, best_acc = (n - test_pos) / n, best_thr = INFINITY;
      for (std::size_t k = 0; k < order.size(); ++k) {
        (yt[order[k]] ? tp : fp) += 1;
        if (k + 1 < order.size() && score[order[k + 1]] == score[order[k]]) continue;
        const double acc = (tp + (n - test_pos - fp)) / n;
        if (acc > best_acc) best_acc = acc, best_thr = score[order[k]];
      }
      // Repeatability: the best local maxima of each image's probability map, scored against
      // its grasp labels (thesis sec. 7.4.4).
      double h = 0, h_trained = 0, h_untrained = 0;
      std::int64_t points = 0;
      const int pp = static_cast<int>(p_.get_int("patch_px"));
      auto probability_map = [&](const ImageFeatures& f) {
        std::vector<double> map(f.label.size(), NAN);
        std::vector<double> row;
        for (std::size_t q = 0; q < map.size(); ++q) {
          if (f.label[q] < 0) continue;
          row.clear();
          append_row(f, q, sc, fb, &row);
          Eigen::VectorXd v =
              Eigen::Map<const Eigen::VectorXd>(row.data(), static_cast<Eigen::Index>(row.size()));
          v = (v.transpose() - mean).array() / sd.array();
          map[q] = probability(v);
        }
        return map;
      };
      const auto n_points = static_cast<std::size_t>(p_.get_int("repeat.points"));
      // Robustness (our reading of eq. 7.18-7.19): the mean over an image's best points under
      // a degraded mask of the distance to the nearest best point under the true mask, in
      // patches, over K = the image diagonal in patches; averaged over the images.
      std::vector<double> deviation(levels.size(), 0.0);
      std::vector<int> deviation_images(levels.size(), 0);
      for (const auto& ri : repeat) {
        const std::vector<double> map = probability_map(ri.f);
        const int cols = ri.f.sc.cols, rows = ri.f.sc.rows;
        const double k_diag = std::hypot(cols, rows);
        const auto reference = best_maxima(map, cols, rows, n_points);
        for (std::size_t l = 0; l < levels.size(); ++l) {
          const auto found = best_maxima(probability_map(ri.degraded[l]), cols, rows, n_points);
          if (reference.empty() || found.empty()) continue;
          double sum = 0;
          for (const auto a : found) {
            double best = INFINITY;
            for (const auto b : reference)
              best = std::min(best, std::hypot(double(a % cols) - double(b % cols),
                                               double(a / cols) - double(b / cols)));
            sum += best / k_diag;
          }
          deviation[l] += sum / static_cast<double>(found.size());
          ++deviation_images[l];
        }
        const bool shown = ri.index < p_.get_int("eval.map_images_per_class");
        Json top = Json::array();
        for (const auto q : best_maxima(map, ri.f.sc.cols, ri.f.sc.rows,
                                        static_cast<std::size_t>(p_.get_int("repeat.points")))) {
          const Eigen::Vector2d centre(
              (static_cast<double>(q % static_cast<std::size_t>(ri.f.sc.cols)) + 0.5) * pp,
              (static_cast<double>(q / static_cast<std::size_t>(ri.f.sc.cols)) + 0.5) * pp);
          if (shown) top.push_back({centre.x(), centre.y()});
          const double term = repeat_term(centre, ri.grasp, ri.labels);
          h += term;
          (ri.trained ? h_trained : h_untrained) += term;
          ++points;
        }
        if (shown) {
          Json pm = Json::array();
          for (double v : map) pm.push_back(std::isnan(v) ? Json(nullptr) : Json(v));
          Json& entry = maps[ri.cls + "_" + std::to_string(ri.index)];
          entry["class"] = ri.cls;
          entry["image"] = "example/images/" + ri.cls + "_" + std::to_string(ri.index) + ".ppm";
          entry["cols"] = ri.f.sc.cols;
          entry["rows"] = ri.f.sc.rows;
          entry["patch_px"] = pp;
          entry["models"][model] = {{"p", pm}, {"top", top}};
        }
      }
      const bool have_repeat = !repeat.empty();
      auto rc = [&](double v) { return have_repeat ? number_cell(v) : Cell{}; };
      out.rows.push_back(
          {model, static_cast<std::int64_t>(x.cols()), static_cast<std::int64_t>(x.rows()),
           static_cast<std::int64_t>(xt.rows()), test_pos, number_cell(auc(score, yt)),
           number_cell(best_acc), number_cell(best_thr), c_cell, g_cell, cv_cell, rc(h),
           rc(h_trained), rc(h_untrained), points,
           points ? number_cell(h / static_cast<double>(points)) : Cell{},
           levels.empty() || !deviation_images[0] ? Cell{}
                                                  : number_cell(deviation[0] / deviation_images[0]),
           levels.size() < 2 || !deviation_images[1]
               ? Cell{}
               : number_cell(deviation[1] / deviation_images[1]),
           levels.size() < 3 || !deviation_images[2]
               ? Cell{}
               : number_cell(deviation[2] / deviation_images[2])});
      for (const auto& pt : roc)
        out.curves.push_back({model, number_cell(pt.fpr), number_cell(pt.tpr)});
    }
    if (!maps.empty())
      out.artifacts["example/maps_" + sets_[i] + ".json"] =
          Json{{"training_set", sets_[i]}, {"images", maps}}.dump() + "\n";
    return out;
  }

 private:
  Params p_;
  std::uint64_t seed_;
  std::vector<std::string> sets_, models_;
  std::vector<io::LabelledImage> jacquard_;  // test images in jacquard mode
};

Aggregation sc_aggregate(const Params& p, const TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  const auto sets = distinct_values(t, "training_set");
  const auto models = distinct_values(t, "model");
  std::vector<std::string> cols{"training_set"};
  for (const auto& m : models) cols.push_back(m);
  Table acc(cols), aucs(cols);
  for (const auto& s : sets) {
    std::vector<Cell> ra{s}, rb{s};
    for (const auto& m : models) {
      const auto a = metric_values(t, "best_accuracy", {{"training_set", s}, {"model", m}});
      const auto b = metric_values(t, "auc", {{"training_set", s}, {"model", m}});
      ra.push_back(a.empty() ? Cell{} : number_cell(a[0]));
      rb.push_back(b.empty() ? Cell{} : number_cell(b[0]));
    }
    acc.add_row(ra);
    aucs.add_row(rb);
  }
  agg.tables.push_back({"best_accuracy",
                        "Best accuracy over thresholds on the test patches (thesis table 7.2 "
                        "layout: rows training sets, columns models)",
                        acc});
  agg.tables.push_back({"auc", "Area under the ROC curve on the test patches", aucs});
  Table rep(std::vector<std::string>{"training_set", "model", "h", "h_trained", "h_untrained",
                                     "points", "h_per_point"});
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "status") != "ok" || t.text(r, "repeat_h").empty()) continue;
    rep.add_row(
        {t.text(r, "training_set"), t.text(r, "model"), number_cell(*t.number(r, "repeat_h")),
         number_cell(*t.number(r, "repeat_h_trained")),
         number_cell(*t.number(r, "repeat_h_untrained")), t.rows()[r][t.column("repeat_points")],
         number_cell(*t.number(r, "repeat_h_per_point"))});
  }
  Table robust(std::vector<std::string>{"training_set", "model", "level", "deviation"});
  const auto levels = p.get_string_list("robust.levels");
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "status") != "ok") continue;
    for (std::size_t l = 0; l < levels.size(); ++l) {
      const auto v = t.number(r, "robust_" + std::to_string(l + 1));
      if (v)
        robust.add_row({t.text(r, "training_set"), t.text(r, "model"), levels[l], number_cell(*v)});
    }
  }
  agg.tables.push_back({"robustness",
                        "Deviation of the best points under each degraded mask from those under "
                        "the true mask: per image the mean over its points of the distance to "
                        "the nearest reference point over the image diagonal (both in patches), "
                        "averaged over the repeatability images (our reading of eq. 7.18-7.19); "
                        "0 = unchanged, lower is more robust",
                        robust});
  agg.tables.push_back({"repeatability",
                        "Repeatability h = sum over images and best points of exp(-d^2 / 2), d the "
                        "distance to the nearest grasp label's border over twice its major axis "
                        "(0 inside; points beyond 3 sigma count 0), split into the training set's "
                        "classes and the others; higher is better",
                        rep});
  agg.tables.push_back({"timing", "Wall time per stage and training set [s]",
                        detail::stage_timing_table(tt.timings), false});
  for (const auto& s : sets) {
    Json f{{"kind", "roc"},
           {"table", "curves.csv"},
           {"series", "model"},
           {"filter", {{"training_set", s}}},
           {"title", "ROC of the grasping-point models, training set " + s}};
    agg.figures.push_back({"roc_" + s,
                           "ROC over the test patches that show the object, one curve per model "
                           "(training set " +
                               s + ").",
                           f.dump()});
  }
  const bool maps =
      p.get_int("eval.map_images_per_class") > 0 && p.get_int("repeat.images_per_class") > 0;
  for (const auto& st : maps ? sets : std::vector<std::string>{}) {
    Json f{{"kind", "grasp_maps"},
           {"maps", "example/maps_" + st + ".json"},
           {"title", "Grasp probability and the best points, training set " + st}};
    agg.figures.push_back({"maps_" + st,
                           "Each model's grasp probability per patch (colour) and its best "
                           "points (crosses) on one image per class; the true grasp region is "
                           "tinted magenta (training set " +
                               st + ").",
                           f.dump()});
  }
  agg.notes_markdown =
      "Synthetic labelled images of the training set's classes (`synth/grasp_images.hpp`), "
      "per-patch shape-context and filter-bank descriptors standardised with the training "
      "statistics, SVMs with C and gamma from a cross-validated grid search, and logistic "
      "regression; the test set is images drawn separately. A patch is positive when enough of "
      "it is grasp region; every patch that shows the object is scored. Repeatability: the best "
      "local maxima of each model's probability map on images of all 8 classes; robustness: how "
      "far those points move when the true mask is replaced by degraded ones.";
  return agg;
}

class ShapeContextStudy final : public Study {
 public:
  std::string name() const override { return "shape-context"; }
  std::string title() const override {
    return "Grasping points from global shape (shape context) against local appearance";
  }
  ParamSchema schema() const override { return sc_schema(); }
  void validate(const Params& p) const override {
    if (p.get_string_list("robust.levels").size() > 3)
      p.fail("robust.levels", "at most 3 levels (the results have columns robust_1..3)");
  }
  std::unique_ptr<StudyPlan> plan(const Params& p, const RunEnv& env) const override {
    std::vector<io::LabelledImage> jacquard;
    if (p.get_string("test_images") == "jacquard") {
      std::filesystem::path dir = p.get_string("jacquard.dir");
      if (dir.is_relative()) {
        if (env.data_root.empty())
          throw DataError("jacquard.dir: " + dir.string() +
                          " is relative and there is no data root (pass --data-root or set "
                          "TABLETOP_DATA)");
        dir = env.data_root / dir;
      }
      jacquard = io::load_jacquard(dir);
    }
    return std::make_unique<ScPlan>(p, env, std::move(jacquard));
  }
  Aggregation aggregate(const Params& p, const TrialTables& t) const override {
    return sc_aggregate(p, t);
  }
};

}  // namespace

std::unique_ptr<Study> make_shape_context_study() { return std::make_unique<ShapeContextStudy>(); }

}  // namespace tabletop::studies
