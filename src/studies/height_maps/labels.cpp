#include "height_maps/labels.hpp"

namespace tabletop::studies::height_maps {

const harness::Labels& labels() {
  static const harness::Labels kTable = {
      {"method_table", "SMSE and MSLL per method"},
      {"summary", "Every metric per resolution, recognition and method"},
      {"example", "Example height maps"},
      {"compact", "compact-support GP"},
      {"fitc", "FITC GP"},
      {"fitc_grid", "FITC GP (grid inducing points)"},
      {"natural", "natural neighbour"},
      {"nearest", "nearest neighbour"},
      {"sod_confidence", "GP on a subset (confidence)"},
      {"sod_uniform", "GP on a subset (uniform)"},
      {"sr", "subset of regressors GP"},
      {"trivial", "trivial (mean height)"},
      {"with", "with recognition"},
      {"without", "without recognition"},
      {"coverage", "coverage"},
      {"msll_all", "MSLL, all cells"},
      {"msll_observed", "MSLL, observed cells"},
      {"smse_obs_truth", "SMSE, observations vs truth"},
      {"smse_pred_obs", "SMSE, prediction vs observations"},
      {"smse_pred_truth_all", "SMSE, prediction vs truth (all cells)"},
      {"smse_pred_truth_observed", "SMSE, prediction vs truth (observed cells)"}};
  return kTable;
}

}  // namespace tabletop::studies::height_maps
