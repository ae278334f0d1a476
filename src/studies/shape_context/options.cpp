#include "shape_context/options.hpp"

namespace tabletop::studies::shape_context {
namespace {

using O = Options;

void declare(OptionSchema<O>& s) {
  s.add_choice("training_sets", training_set_names(),
               "The thesis's training sets: pencils; mugs and cups; pencils, erasers and "
               "martini glasses; pencils and mugs.",
               &O::training_sets);
  s.add_choice("models", model_names(),
               "SCOrigSVM (both features, SVM), SCSVM (shape context, SVM), OrigSVM (filter "
               "bank, SVM), OrigLog (filter bank, logistic regression).",
               &O::models);
  s.add("images.train_per_class", {1, 100000}, "Synthetic training images per class.",
        &O::train_per_class);
  s.add_enum("images.test",
             {{"synthetic", TestImages::kSynthetic},
              {"jacquard", TestImages::kJacquard},
              {"cornell", TestImages::kCornell}},
             "Test on synthetic images of the training set's classes, on the Jacquard sample, or "
             "on Cornell images (other objects, real or rendered: generalisation).",
             &O::test_images);
  s.when("images.test", "synthetic", [&] {
    s.add("images.test_per_class", {1, 100000}, "Synthetic test images per class.",
          &O::test_per_class);
  });
  s.when("images.test", "jacquard", [&] {
    s.add("jacquard.dir",
          "Jacquard views (*_RGB.png, *_mask.png, *_grasps.txt); relative paths are under the "
          "data root.",
          &O::jacquard_dir);
    s.add_enum("jacquard.label",
               {{"centres", JacquardLabel::kCentres}, {"rectangles", JacquardLabel::kRectangles}},
               "What is positive in a Jacquard view: a patch holding a grasp point (a grasp "
               "rectangle's centre; 7.5% of the sample's scored patches), or a patch at least "
               "patches.positive_fraction inside the union of the rectangles on the object "
               "(38-186 rectangles per view cover 47-100% of each object: 68% positive).",
               &O::jacquard_label);
    s.add_enum("jacquard.protocol",
               {{"transfer", JacquardProtocol::kTransfer},
                {"leave_one_object_out", JacquardProtocol::kLeaveOneObjectOut}},
               "transfer: the models are trained on synthetic images of each training set and "
               "tested on every Jacquard view. leave_one_object_out: one trial per Jacquard "
               "object (the views' id after the first '_'), trained on the other objects' "
               "views and tested on its own (training_sets is then not used).",
               &O::jacquard_protocol);
    s.add("jacquard.map_views", {0, 1000},
          "Jacquard test views per object shown in the probability-map figures, with their "
          "grasp points (0: none).",
          &O::map_test_views);
  });
  s.when("images.test", "cornell", [&] {
    s.add("cornell.dir",
          "Cornell images (pcdNNNNr.png with pcdNNNNcpos.txt, searched recursively); relative "
          "paths are under the data root. The dataset has no masks: the object is the largest "
          "dark region the bright backdrop encloses (grasp/backdrop.hpp). Positives: patches "
          "holding a rectangle's centre.",
          &O::cornell_dir);
    s.add("cornell.map_views", {0, 1000},
          "Cornell images shown in the probability-map figures, with their grasp points (0: "
          "none).",
          &O::map_test_views);
  });
  using P = PatchOptions;
  s.add("patches.positive_fraction", {0.01, 1.0},
        "A patch is positive when at least this fraction of its pixels is grasp region.",
        &O::patches, &P::positive_fraction);
  s.add("patches.object_fraction", {0.0, 1.0},
        "Patches with at least this fraction of object pixels are scored (and sampled).",
        &O::patches, &P::object_fraction);
  s.add("patches.negatives_per_positive", {1, 100},
        "Training negatives sampled per positive (balanced training sets).", &O::patches,
        &P::negatives_per_positive);
  s.add("patches.max_positives_per_image", {1, 10000},
        "At most this many positive training patches per image (uniformly sampled).", &O::patches,
        &P::max_positives_per_image);
  using SC = grasp::ShapeContextParams;
  s.add("shape_context.samples", {10, 5000}, "Contour points N.", &O::shape_context, &SC::samples);
  s.add("shape_context.angle_bins", {1, 72}, "Angle bins of the log-polar histogram.",
        &O::shape_context, &SC::angle_bins);
  s.add("shape_context.radius_bins", {1, 20}, "Log-radius bins.", &O::shape_context,
        &SC::radius_bins);
  s.add("patches.size_px", {2, 100}, "Patch edge [px].", &O::shape_context, &SC::patch_px);
  s.add("patches.window_radii", {0, 20},
        "The three scales: windows of (2k+1) x (2k+1) patches around each patch.",
        &O::shape_context, &SC::window_radii);
  using G = learn::SvmGridParams;
  s.add("svm.log2_c", {-20, 20}, "Grid of log2 C for the SVMs' cross-validated search.", &O::svm,
        &G::log2_c);
  s.add("svm.log2_gamma", {-30, 10},
        "Grid of log2 gamma (gamma = 1 / (2 sigma^2), standardised features).", &O::svm,
        &G::log2_gamma);
  s.add("svm.folds", {2, 20}, "Cross-validation folds of the grid search.", &O::svm, &G::folds);
  s.add("logistic.c", {1e-6, 1e6}, "Inverse L2 strength of the logistic regression.", &O::logistic,
        &grasp::LogisticParams::c);
  s.add("repeat.images_per_class", {0, 10000},
        "Repeatability images per class, all 8 classes (trained or not); 0: skip.",
        &O::repeat_images_per_class);
  s.add("repeat.points", {1, 1000}, "Best grasping points (local maxima) per image.",
        &O::repeat_points);
  s.add_choice("robust.levels", {"dilated", "ragged", "box"},
               "Degraded segmentations for the robustness test, in decreasing quality (at most "
               "3; results in robust_1..3): the mask dilated, eroded with a ragged outline, the "
               "bounding box.",
               &O::robust_levels);
  s.add("robust.dilate_px", {1, 100}, "Dilation of the `dilated` mask [px].", &O::robust_dilate_px);
  s.add("eval.map_images_per_class", {0, 100},
        "Repeatability images per class shown in the probability-map figures (0: none).",
        &O::map_images_per_class);
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  if (o.robust_levels.size() > 3)
    p.fail("robust.levels", "at most 3 levels (the results have columns robust_1..3)");
}

}  // namespace tabletop::studies::shape_context
