#pragma once
// Registering a known object model to an observed cloud (thesis sec. 7.2.4): ICP with
// closest-point correspondences (Besl & McKay 1992) minimising the mean squared distance
// (eq. 7.3), and weighted ICP (Maurer et al. 1996; thesis algorithm 3) whose per-point weights
// (the plausibility of the completed cloud's points) enter the centroids, the cross-covariance
// and the error.
//
// Direction: every data point (the observed, possibly completed, cloud) is paired with its
// closest model point, so a partial view is matched to the part of the model it shows. The pose
// maps model coordinates to data coordinates.
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tabletop::registration {

/// Nearest-neighbour index over a model's points (an exact k-d tree: FLANN, the library under
/// PCL's k-d tree; kept out of this header).
/// Immutable after construction.
class ModelIndex {
 public:
  /// Throws std::invalid_argument for an empty or non-finite point set.
  explicit ModelIndex(std::vector<Eigen::Vector3d> points);
  ~ModelIndex();
  ModelIndex(ModelIndex&&) noexcept;
  ModelIndex& operator=(ModelIndex&&) noexcept;

  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /// Index of the model point closest to q and its squared distance [m^2].
  std::pair<std::size_t, double> nearest(const Eigen::Vector3d& q) const;
  /// The same for a batch of queries (one search call: much faster per query).
  void nearest(const std::vector<Eigen::Vector3d>& queries, std::vector<std::size_t>* indices,
               std::vector<double>* sq_dists) const;

 private:
  struct Tree;
  std::vector<Eigen::Vector3d> points_;
  std::unique_ptr<Tree> tree_;
};

/// The rigid transform T minimising sum_i w_i |dst_i - T src_i|^2 (Horn / Arun et al.;
/// eq. 7.4-7.5): weighted centroids, the weighted cross-covariance H = sum w_i (src_i - c_s)(dst_i
/// - c_d)^T, its SVD H = U S V^T and R = V diag(1, 1, det(V U^T)) U^T, so R is a rotation even
/// where the best orthogonal map would be a reflection. Empty `weights` means all 1. Throws
/// std::invalid_argument for mismatched sizes, negative or non-finite weights, or a total weight
/// of 0.
Eigen::Isometry3d weighted_rigid_fit(const std::vector<Eigen::Vector3d>& src,
                                     const std::vector<Eigen::Vector3d>& dst,
                                     const std::vector<double>& weights);

struct IcpParams {
  int max_iterations = 100;
  // Stop when the (weighted) mean squared error decreases by less than this fraction.
  double relative_tolerance = 1e-6;
  // Stop when an iteration moves the pose by less than these.
  double min_rotation_rad = 1e-7;
  double min_translation_m = 1e-7;
};

struct IcpResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // model -> data
  // Final (weighted) mean squared distance of the data points to their closest model points
  // under `pose` [m^2] (eq. 7.3; weighted: sum w d^2 / sum w).
  double mse = 0;
  int iterations = 0;       // pose updates made
  bool converged = false;   // stopped by a tolerance, not by max_iterations
  std::size_t queries = 0;  // closest-point queries made (correspondences computed)
};

/// ICP from `initial` (model -> data). `weights` empty: plain ICP (Besl & McKay); otherwise one
/// non-negative weight per data point (weighted ICP). Each iteration pairs every data point with
/// its closest model point under the current pose, then solves weighted_rigid_fit for the pose.
/// The error never increases between iterations. Throws std::invalid_argument for an empty data
/// set, non-finite data, mismatched or invalid weights, or max_iterations < 1.
IcpResult icp(const ModelIndex& model, const std::vector<Eigen::Vector3d>& data,
              const std::vector<double>& weights, const Eigen::Isometry3d& initial,
              const IcpParams& params);

/// The (weighted) mean squared closest-point distance of `data` to the model under `pose`.
double registration_mse(const ModelIndex& model, const std::vector<Eigen::Vector3d>& data,
                        const std::vector<double>& weights, const Eigen::Isometry3d& pose);

/// Pose errors of an estimate against the truth (both model -> data): the rotation angle of
/// R_est^T R_true [rad], the translation distance [m], ADD (mean distance of the model points
/// under the two poses) and ADD-S (mean distance from each point under the truth to the closest
/// point under the estimate: indifferent to the object's symmetries; Hinterstoisser et al. 2012).
struct PoseError {
  double rotation_rad = 0, translation_m = 0, add_m = 0, adds_m = 0;
};
PoseError pose_error(const ModelIndex& model, const Eigen::Isometry3d& estimate,
                     const Eigen::Isometry3d& truth);

}  // namespace tabletop::registration
