#include "segment_entropy/options.hpp"

#include <cmath>

#include "tabletop/core/table.hpp"

namespace tabletop::studies::segment_entropy {
namespace {

using O = Options;

void declare_scene(OptionSchema<O>& s) {
  using S = SceneOptions;
  s.add("scene.min_objects", {1, 10}, "Fewest objects per synthetic scene.", &O::scene,
        &S::min_objects);
  s.add("scene.max_objects", {1, 10}, "Most objects per synthetic scene.", &O::scene,
        &S::max_objects);
  s.add_choice("scene.placements", {"next_to", "in_front_of", "on_top_of"},
               "How each added object stands against an earlier one (drawn uniformly from "
               "these): side by side across the view, nearer the camera, stacked.",
               &O::scene, &S::placements);
  s.add("scene.max_gap_m", {0.0, 0.05},
        "Gap between touching objects, uniform in [0, this] [m] (below the clustering "
        "tolerance, so they merge).",
        &O::scene, &S::max_gap_m);
  s.add("scene.similar_colours", "Every object's hue within scene.similar_hue_deg of the first's.",
        &O::scene, &S::similar_colours);
  s.add("scene.similar_hue_deg", {0.0, 180.0}, "Hue spread of similar colours [deg].", &O::scene,
        &S::similar_hue_deg);
  s.add("scene.texture_deg", {0.0, 90.0}, "Amplitude of each object's hue texture [deg].",
        &O::scene, &S::texture_deg);
  s.add("scene.hue_noise_deg", {0.0, 90.0}, "Per-point hue noise of the camera [deg].", &O::scene,
        &S::hue_noise_deg);
}

void declare_camera_and_segmentation(OptionSchema<O>& s) {
  using C = CameraOptions;
  s.add("camera.width", {16, 1280},
        "Image width [px] of study 3's stereo head: the middle of its 525 px focal-length view "
        "(a crop, so the depth noise stays that of the full camera; 320 x 240 sees about "
        "0.7 m x 0.5 m at the table's middle).",
        &O::camera, &C::width);
  s.add("camera.height", {12, 960}, "Image height [px].", &O::camera, &C::height);
  s.add("camera.disparity_noise_px", {0.0, 5.0}, "Std of the stereo disparity noise [px].",
        &O::camera, &C::disparity_noise_px);
  using G = SegmentationOptions;
  s.add("segmentation.plane_inlier_m", {1e-4, 0.1},
        "Inlier distance of the support-plane RANSAC [m].", &O::segmentation, &G::plane_inlier_m);
  s.add("segmentation.min_height_m", {0.0, 0.1},
        "Points higher than this above the plane are object points [m].", &O::segmentation,
        &G::min_height_m);
  s.add("segmentation.max_height_m", {0.01, 5.0}, "... and no higher than this [m].",
        &O::segmentation, &G::max_height_m);
  using K = segment::ClusterParams;
  s.add("segmentation.cluster_tolerance_m", {1e-4, 0.2},
        "Euclidean clustering: points closer than this join a cluster [m].", &O::segmentation,
        &G::cluster, &K::tolerance_m);
  s.add("segmentation.cluster_min_points", {1, 1000000}, "Smaller clusters are dropped.",
        &O::segmentation, &G::cluster, &K::min_points);
  s.add("segmentation.touch_distance_m", {0.0, 0.1},
        "Two objects whose points come closer than this touch: their union is an incorrect "
        "(constructed) segment [m]. The default is the clustering tolerance: the pairs the "
        "bottom-up segmenter can merge.",
        &O::segmentation, &G::touch_distance_m);
  using P = segment::PurityParams;
  s.add("purity.min_share", {1e-3, 0.5},
        "An object is in a hypothesis when it gives at least this share of its points ...",
        &O::purity, &P::min_share);
  s.add("purity.min_object_points", {1, 100000}, "... and at least this many.", &O::purity,
        &P::min_object_points);
  s.add("purity.min_coverage", {0.01, 1.0},
        "A one-object hypothesis is correct when it holds this share of the object's points "
        "(else a fragment, left out).",
        &O::purity, &P::min_coverage);
}

void declare_features_and_detection(OptionSchema<O>& s) {
  using F = segment::EntropyParams;
  s.add("features.hue_bins", {2, 360}, "Hue histogram bins.", &O::features, &F::hue_bins);
  s.add("features.bb_bins", {2, 100}, "Bins per axis of the box histograms.", &O::features,
        &F::bb_bins);
  s.add("features.grid_cell_m", {1e-3, 0.1}, "Voxel and slice width of the fixed grid [m].",
        &O::features, &F::grid_cell_m);
  s.add("features.grid_size_m", {0.02, 4.0},
        "Side of the fixed grid [m] (a whole number of cells): the part of the scene a segment "
        "is measured against.",
        &O::features, &F::grid_size_m);
  using D = DetectionOptions;
  s.add("detection.train_per_class", {2, 10000}, "Training segments of each class per split.",
        &O::detection, &D::train_per_class);
  s.add("detection.splits", {1, 100}, "Random training / test splits.", &O::detection, &D::splits);
  s.add("detection.min_test_per_class", {1, 10000},
        "A transfer (trained on synthetic, tested on a recorded source or on clusters) runs "
        "only when its test set has at least this many segments of each class.",
        &O::detection, &D::min_test_per_class);
  using V = learn::SvmGridParams;
  s.add("detection.svm.log2_c", {-20, 20}, "Grid of log2 C of the SVM's grid search.",
        &O::detection, &D::svm, &V::log2_c);
  s.add("detection.svm.log2_gamma", {-30, 10}, "Grid of log2 gamma (features in [0, 1]).",
        &O::detection, &D::svm, &V::log2_gamma);
  s.add("detection.svm.folds", {2, 20}, "Cross-validation folds of the grid search.", &O::detection,
        &D::svm, &V::folds);
}

void declare_repair(OptionSchema<O>& s) {
  using R = RepairOptions;
  s.add_choice("repair.methods", repair_names(),
               "Repairs compared per scene: none (the clusters as they are), clicks (seed balls "
               "at the true object centres, then graph cut), dialog (figure 5.2 with the "
               "scripted person).",
               &O::repair, &R::methods);
  s.add("repair.training_scenes", {1, 10000},
        "Synthetic scenes (their own seeds) whose segments train the classifier that ranks "
        "hypotheses for the dialog.",
        &O::repair, &R::training_scenes);
  s.add("repair.click_radius_m", {0.001, 0.2}, "Radius of each click's seed ball [m].", &O::repair,
        &R::click_radius_m);
  using DP = segment::DialogParams;
  s.add("repair.dialog.max_questions", {1, 1000}, "Questions the robot may ask per scene.",
        &O::repair, &R::dialog, &DP::max_questions);
  s.add("repair.dialog.min_part_points", {1, 100000},
        "A split leaving a part with fewer points is undone.", &O::repair, &R::dialog,
        &DP::min_part_points);
  using RS = segment::ResegmentParams;
  s.add("repair.resegment.neighbours", {1, 100}, "k of the points' nearest-neighbour graph.",
        &O::repair, &R::dialog, &DP::resegment, &RS::neighbours);
  s.add("repair.resegment.colour_components", {1, 20}, "Gaussians per label's colour mixture.",
        &O::repair, &R::dialog, &DP::resegment, &RS::colour_components);
  s.add("repair.resegment.smoothness", {0.0, 1000.0}, "Weight of the Potts term.", &O::repair,
        &R::dialog, &DP::resegment, &RS::smoothness);
  s.add("repair.resegment.position_weight", {0.0, 100.0},
        "Weight of the position Gaussian's -ln likelihood.", &O::repair, &R::dialog, &DP::resegment,
        &RS::position_weight);
  s.add("repair.resegment.max_iterations", {1, 1000}, "Model-fit and cut rounds at most.",
        &O::repair, &R::dialog, &DP::resegment, &RS::max_iterations);
  using OP = segment::OracleParams;
  s.add("repair.oracle.wrong_rate", {0.0, 1.0}, "Share of the scripted person's wrong answers.",
        &O::repair, &R::oracle, &OP::wrong_rate);
  s.add("repair.oracle.vague_rate", {0.0, 1.0},
        "Share of vague answers among the rest ('I am not sure').", &O::repair, &R::oracle,
        &OP::vague_rate);
}

void declare(OptionSchema<O>& s) {
  s.add_choice("sources", source_names(),
               "Scene sources, each a factor: synthetic coloured table tops, the mOSD clouds, "
               "the YCB-Video frames (recorded: under the data root).",
               &O::sources);
  s.add("scenes", {1, 100000}, "Synthetic scenes.", &O::scenes);
  s.add("alone_orientations", {0, 64},
        "Each synthetic object is also rendered alone in this many orientations (turns of "
        "360 / n degrees; correct segments).",
        &O::alone_orientations);
  declare_scene(s);
  declare_camera_and_segmentation(s);
  declare_features_and_detection(s);
  declare_repair(s);
  using RO = RecordedOptions;
  recorded::add_folder_keys(s, &O::recorded, &RO::mosd);
  s.add("recorded.ycb_video_dir",
        "YCB-Video folder with frames/ and models/; relative: under the data root.", &O::recorded,
        &RO::ycb_video_dir);
  s.add("recorded.stride", {1, 16}, "Every stride-th pixel of a recorded image in u and v.",
        &O::recorded, &RO::stride);
  s.add("example_scene", {0, 100000},
        "The synthetic scene drawn before and after repair, with its transcript in the report.",
        &O::example_scene);
}

}  // namespace

const std::vector<std::string>& source_names() {
  static const std::vector<std::string> kNames{"synthetic", "mosd", "ycb_video"};
  return kNames;
}

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  if (o.scene.max_objects < o.scene.min_objects)
    p.fail("scene.max_objects", std::to_string(o.scene.max_objects) +
                                    " is below scene.min_objects (" +
                                    std::to_string(o.scene.min_objects) + ")");
  if (o.segmentation.max_height_m <= o.segmentation.min_height_m)
    p.fail("segmentation.max_height_m",
           number_label(o.segmentation.max_height_m) + " is not above segmentation.min_height_m");
  const double cells = o.features.grid_size_m / o.features.grid_cell_m;
  if (std::abs(cells - std::round(cells)) > 1e-9 * cells || std::round(cells) > 400)
    p.fail("features.grid_size_m", number_label(o.features.grid_size_m) +
                                       " is not a whole number (at most 400) of "
                                       "features.grid_cell_m = " +
                                       number_label(o.features.grid_cell_m));
  if (o.detection.svm.folds > 2 * o.detection.train_per_class)
    p.fail("detection.svm.folds", std::to_string(o.detection.svm.folds) +
                                      " folds of 2 x detection.train_per_class = " +
                                      std::to_string(2 * o.detection.train_per_class) +
                                      " training segments: at most one fold per segment");
  if (o.example_scene >= o.scenes)
    p.fail("example_scene", std::to_string(o.example_scene) + " is not below scenes (" +
                                std::to_string(o.scenes) + ")");
}

}  // namespace tabletop::studies::segment_entropy
