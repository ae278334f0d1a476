#include "occupancy_kernels/labels.hpp"

namespace tabletop::studies::occupancy_kernels {

const harness::Labels& labels() {
  static const harness::Labels kTable = {{"kernel_table", "AUC of the unobserved cells per kernel"},
                                         {"auc", "AUC per method, sample count and cell subset"},
                                         {"camera_vs_gp", "Camera-only grid against the GP grid"},
                                         {"hyperparameters", "Learned hyperparameters"},
                                         {"optimizer", "Hyperparameter optimisation outcomes"},
                                         {"paired_kernels", "Kernels paired by scene"},
                                         {"roc_mean", "Mean ROC curves"},
                                         {"roc_kernels", "ROC per kernel"},
                                         {"roc_samples", "ROC per free-sample count"},
                                         {"auc_box", "AUC per kernel"},
                                         {"example", "Example scene"},
                                         {"n_free", "free samples"},
                                         {"subset", "cells"},
                                         {"all", "all cells"},
                                         {"unobserved", "unobserved cells"},
                                         {"camera", "camera only"},
                                         {"SE", "SE"},
                                         {"SEARD", "SE-ARD"},
                                         {"Mat3", "Matérn 3/2"},
                                         {"Mat1", "Matérn 1/2"},
                                         {"Mat5", "Matérn 5/2"},
                                         {"RQ", "rational quadratic"},
                                         {"NN", "neural network"},
                                         {"auc_all", "AUC, all cells"},
                                         {"auc_unobserved", "AUC, unobserved cells"},
                                         {"camera_mean", "camera-only mean"},
                                         {"gp_mean", "GP mean"},
                                         {"gp_wins", "GP better"},
                                         {"mean_difference", "mean difference"},
                                         {"difference_ci95_low", "difference 95% CI low"},
                                         {"difference_ci95_high", "difference 95% CI high"},
                                         {"wilcoxon_p", "Wilcoxon p"},
                                         {"p_holm", "Holm p"},
                                         {"kernel_a", "kernel A"},
                                         {"kernel_b", "kernel B"},
                                         {"a_wins", "A better"},
                                         {"n_pairs", "pairs"},
                                         {"median_difference", "median difference"},
                                         {"laplace_not_converged", "Laplace not converged"},
                                         {"log_ell", "log length scale"},
                                         {"log_ell1", "log length scale 1"},
                                         {"log_ell2", "log length scale 2"},
                                         {"log_sf", "log signal std"},
                                         {"log_sigma", "log sigma"},
                                         {"log_sigma0", "log sigma0"}};
  return kTable;
}

}  // namespace tabletop::studies::occupancy_kernels
