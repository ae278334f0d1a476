#pragma once
// The options of study 7 (shape-context): every configuration key is a field here, declared
// once in options.cpp with its doc and range; its default is the field's initial value.
#include <string>
#include <vector>

#include "tabletop/core/options.hpp"
#include "tabletop/grasp/logistic.hpp"
#include "tabletop/grasp/shape_context.hpp"
#include "tabletop/learn/svm.hpp"

namespace tabletop::studies::shape_context {

enum class TestImages { kSynthetic, kJacquard, kCornell };
/// What is positive in a Jacquard view: patches holding a grasp rectangle's centre (the grasp
/// points), or patches mostly inside the union of the rectangles (which cover most of the object).
enum class JacquardLabel { kCentres, kRectangles };
/// How the Jacquard views are used: as the test set of models trained on synthetic images, or
/// leave one object out (train on the other objects' views, test on its own).
enum class JacquardProtocol { kTransfer, kLeaveOneObjectOut };

/// The names of the method table's training sets and models (methods.cpp), in its order.
const std::vector<std::string>& training_set_names();
const std::vector<std::string>& model_names();

struct PatchOptions {
  double positive_fraction = 0.3;  // of grasp-region pixels that makes a patch positive
  double object_fraction = 0.1;    // of object pixels that makes a patch scored (and sampled)
  int negatives_per_positive = 1;
  int max_positives_per_image = 30;
};

struct Options {
  std::vector<std::string> training_sets = training_set_names();
  std::vector<std::string> models = model_names();
  int train_per_class = 20;
  TestImages test_images = TestImages::kSynthetic;
  int test_per_class = 10;
  std::string jacquard_dir = "grasp_images/jacquard";  // relative: under the data root
  std::string cornell_dir = "grasp_images/cornell";
  JacquardLabel jacquard_label = JacquardLabel::kCentres;
  JacquardProtocol jacquard_protocol = JacquardProtocol::kTransfer;
  PatchOptions patches;
  grasp::ShapeContextParams shape_context;  // contour samples, bins, patch size, window radii
  learn::SvmGridParams svm{.log2_c = {-3, -1, 1, 3, 5, 7}, .log2_gamma = {-11, -9, -7, -5, -3}};
  grasp::LogisticParams logistic;
  int repeat_images_per_class = 10;  // all 8 classes; 0: no repeatability
  int repeat_points = 10;            // best grasping points per image
  std::vector<std::string> robust_levels{"dilated", "ragged", "box"};
  int robust_dilate_px = 8;
  int map_images_per_class = 1;  // repeatability images shown in the probability-map figures
  int map_test_views = 1;        // recorded test views per object shown in the map figures
};

const OptionSchema<Options>& options();
/// Cross-key checks (Params::fail naming the key).
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::shape_context
