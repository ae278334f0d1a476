#include "shape_completion/labels.hpp"

namespace tabletop::studies::shape_completion {

const harness::Labels& labels() {
  static const harness::Labels kTable = {
      {"summary", "Deviation from the true surface per search and method"},
      {"table:faces", "Faces per mesh"},
      {"panels", "Per view"},
      {"per_object", "Deviation per object"},
      {"plausibility_curve", "Plausibility against deviation (fit)"},
      {"plausibility_fit", "Plausibility fit"},
      {"plausibility_scatter", "Plausibility against deviation"},
      {"deviation_shift", "Deviation, shift search"},
      {"objects_shift", "Deviation per object, shift search"},
      {"centroid_shift", "Centroid error, shift search"},
      {"deviation_shift_orientation", "Deviation, shift and orientation search"},
      {"objects_shift_orientation", "Deviation per object, shift and orientation search"},
      {"centroid_shift_orientation", "Centroid error, shift and orientation search"},
      {"plausibility", "Plausibility"},
      {"example", "Example completion"},
      {"none", "no search"},
      {"shift", "shift"},
      {"shift_orientation", "shift and orientation"},
      {"cloud", "cloud only"},
      {"delaunay", "Delaunay"},
      {"box_tea", "tea box"},
      {"meshes", "meshes"},
      {"empty", "empty"},
      {"median_dev_mm_mean", "median deviation [mm], mean"},
      {"median_dev_mm_median", "median deviation [mm], median"},
      {"mean_dev_mm_mean", "mean deviation [mm], mean"},
      {"q3_dev_mm_mean", "upper-quartile deviation [mm], mean"},
      {"max_dev_mm_mean", "max deviation [mm], mean"},
      {"faces_mean", "faces, mean"},
      {"centroid_error_pct_mean", "centroid error [%], mean"},
      {"centroid_ci95_low", "centroid 95% CI low"},
      {"centroid_ci95_high", "centroid 95% CI high"},
      {"dev_median_mm", "median deviation [mm]"},
      {"centroid_error_pct", "centroid error [%]"},
      {"orientation_deg", "orientation [deg]"},
      {"dev_median_norm", "median deviation / object size"},
      {"slope_std", "slope std"},
      {"noise_std", "noise std"}};
  return kTable;
}

}  // namespace tabletop::studies::shape_completion
