#include "haptic_exploration/labels.hpp"

namespace tabletop::studies::haptic_exploration {

const harness::Labels& labels() {
  static const harness::Labels kTable = {
      {"auc_area", "Area under the AUC-over-steps curve"},
      {"at_steps", "Metrics at chosen steps"},
      {"over_steps", "Metrics over exploration steps"},
      {"exploration", "Exploration episodes"},
      {"hyperparameters", "Learned hyperparameters"},
      {"paired", "PRM-U3 against the others, paired by scene"},
      {"auc_unknown_over_steps", "AUC of the unknown cells over steps"},
      {"auc_all_over_steps", "AUC of all cells over steps"},
      {"stc_vs_prm_u3", "STC against PRM-U3"},
      {"variance_over_steps", "Variance over steps"},
      {"prm_u1", "PRM-U1"},
      {"prm_u2", "PRM-U2"},
      {"prm_u3", "PRM-U3"},
      {"stc", "STC (circumnavigation)"},
      {"og", "occupancy grid"},
      {"gp SE", "GP (SE)"},
      {"gp SEARD", "GP (SEARD)"},
      {"gp", "GP"},
      {"panel", "map"},
      {"strategy", "strategy"},
      {"auc_all", "AUC, all cells"},
      {"auc_unknown", "AUC, unknown cells"},
      {"auc_area_all", "AUC area, all cells"},
      {"auc_area_unknown", "AUC area, unknown cells"},
      {"latent_variance_sum", "latent variance sum"},
      {"variance_sum", "variance sum"},
      {"path_length", "path length [cells]"},
      {"path_length_mean", "mean path length [cells]"},
      {"steps_mean", "mean steps"},
      {"replans_mean", "mean replans"},
      {"contacts_mean", "mean contacts"},
      {"false_alarms_mean", "mean false alarms"},
      {"plans_mean", "mean plans"},
      {"stopped_early", "stopped early"},
      {"newton_per_update_mean", "mean Newton steps per update"},
      {"u3_wins", "PRM-U3 better"},
      {"wilcoxon_p", "Wilcoxon p"},
      {"p_holm", "Holm p"},
      {"n_pairs", "pairs"},
      {"mean_difference", "mean difference"},
      {"log_ell", "log length scale"},
      {"log_sf", "log signal std"}};
  return kTable;
}

}  // namespace tabletop::studies::haptic_exploration
