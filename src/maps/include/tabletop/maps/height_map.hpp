#pragma once
// Height of each table-top cell from stereo clouds (thesis eq. 4.28-4.31): the clouds are inserted
// into a 3D occupancy octree by ray casting from the sensor origin; every voxel of the column over
// a cell votes occupied (+1), free (-1) or nothing (0); the cell's height is the voxel boundary
// that best separates occupied votes below from free votes above, and the disagreement left over is
// a cost c in [0, 1] that scales the measurement variance, R1 = c * sigma1^2.
//
// Table frame throughout: metres, z up, the table surface at z = 0, the grid's corner at the
// origin. Cell (w, v) covers [w * dx, (w + 1) * dx) x [v * dy, (v + 1) * dy) with dx = size_x_m /
// cols and dy = size_y_m / rows; w runs along x (columns), v along y (rows); index = v * cols + w.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace tabletop::maps {

struct HeightGridSpec {
  int cols = 250;         // cells along table x (index w)
  int rows = 250;         // cells along table y (index v)
  double size_x_m = 1.0;  // extent of the grid along x
  double size_y_m = 1.0;  // extent of the grid along y
};

/// Where the voxel log-odds live. Both give the same log-odds on every voted voxel (tested): kDense
/// applies OctoMap's insertPointCloud update (its own ray keys, one update per voxel and cloud,
/// hits over misses, the hit/miss log-odds and clamping of the octree) to a dense block holding
/// only the voted columns, and so skips the hash sets of computeUpdate and the updates of the
/// octree nodes outside the columns; kOctoMap inserts into an octomap::OcTree and reads its leaves.
enum class VoxelBackend { kDense, kOctoMap };

struct VoxelVoteParams {
  double resolution_m = 0.004;  // voxel edge; the default is the cell of 250 x 250 cells over 1 m
  double l_free = -0.4;         // a voxel with log-odds below this votes free (-1)
  double l_occ = 0.85;          // a voxel with log-odds above this votes occupied (+1)
  double max_height_m = 0.5;    // top of the voted column (it starts at the table, z = 0)
  double prob_hit = 0.7;        // OctoMap sensor model: p(occ) of a voxel holding a ray's endpoint
  double prob_miss = 0.4;       // OctoMap sensor model: p(occ) of a voxel a ray passes through
  double max_range_m = 3.0;     // points farther than this from the origin only clear free space
  VoxelBackend backend = VoxelBackend::kDense;
  int threads =
      1;  // kDense: threads tracing the rays of a cloud (the result does not depend on it)
};

/// One stereo cloud: points and the sensor origin, both in the table frame [m].
struct Cloud {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();
};

/// Per-cell result of heights_from_clouds; every vector has cols * rows entries, index v * cols +
/// w.
struct HeightMeasurement {
  int cols = 0;
  int rows = 0;
  std::vector<double> height_m;        // chosen voxel boundary; NaN where not measured
  std::vector<double> cost;            // c in [0, 1], 0 = a perfectly consistent column; NaN where
                                       // not measured
  std::vector<int> voters;             // N: voxels of the column with a non-zero vote
  std::vector<std::uint8_t> measured;  // 0: no voting voxel in the column (N = 0)
};

/// Height of one column of votes.
struct ColumnHeight {
  double height_m = std::numeric_limits<double>::quiet_NaN();  // NaN when voters == 0
  double cost = std::numeric_limits<double>::quiet_NaN();      // in [0, 1]; NaN when voters == 0
  int voters = 0;                                              // non-zero votes in the column
  bool measured() const { return voters > 0; }
};

/// Height of a column of voxel votes. votes_bottom_up[k] in {-1, 0, +1} is the vote of the voxel
/// covering [k * voxel_m, (k + 1) * voxel_m) above the table; 0 is an unknown or undecided voxel
/// and does not count as a voter. The candidate heights are the voxel boundaries h_j = j * voxel_m,
/// j = 0 .. K (K = votes_bottom_up.size()), and the cost of h_j is
///   c*(h_j) = (sum of the votes above h_j) - (sum of the votes below h_j) = S - 2 B_j,
/// with S the sum of all votes and B_j the sum of the votes of voxels 0 .. j-1. The height is the
/// minimiser of c*, i.e. the maximiser of the prefix sum B_j. Ties go to the highest minimiser at
/// or below top_occ, the top boundary of the highest +1 voxel (0 if there is none; every tie above
/// it is only an unknown gap over the highest occupied voxel, which no vote supports). So a
/// column with free votes but no occupied one (a shadow: unknown below, free above) reads 0, and a
/// stray free vote just below a surface (a ray grazing a voxel) ties with h = 0 but keeps the
/// surface. An unknown gap between occupied votes below and free votes above reads as its bottom.
/// With N voters, c* = -N + 2 * (number of voters inconsistent with h), because every consistent
/// voter (+1 below h, -1 above) adds -1 and every inconsistent one +1; so c*(h) ranges over [-N, N]
/// across all h, but its minimum lies in [-N, 0], since c*(h_0) = S and c*(h_K) = -S cannot both
/// be positive. Hence the normalised cost c = c* / N + 1 = 2 * (inconsistent voters) / N lies in
/// [0, 1]: 0 for a perfectly consistent column, 1 when the best height still leaves half of the
/// voters inconsistent. A column without voters is unmeasured (NaN height and cost, voters 0).
/// Throws std::invalid_argument for a vote outside {-1, 0, +1} or voxel_m not finite and > 0.
ColumnHeight column_height(const std::vector<int>& votes_bottom_up, double voxel_m);

/// Log-odds of the voxels of every cell's column, after inserting the clouds as heights_from_clouds
/// does (same arguments, same errors). NaN marks a voxel no ray touched (no OctoMap node).
struct ColumnLogOdds {
  int cols = 0, rows = 0, voxels = 0;  // voxels: per column, bottom up
  std::vector<float> log_odds;         // index ((v * cols) + w) * voxels + k
  float at(int w, int v, int k) const {
    return log_odds[(static_cast<std::size_t>(v) * cols + w) * voxels + k];
  }
};
ColumnLogOdds column_log_odds(const std::vector<Cloud>& clouds, const HeightGridSpec& spec,
                              const VoxelVoteParams& params);

/// Heights of the cells of `spec` from the clouds (eq. 4.28-4.31). Every cloud is inserted into one
/// octomap::OcTree of edge resolution_m with ray insertion from its sensor origin (prob_hit,
/// prob_miss, max_range_m; OctoMap's default clamping); within one cloud a voxel gets at most one
/// update, and a voxel holding an endpoint is updated as a hit only. Non-finite points are skipped.
/// params.backend chooses the octree itself or the dense block with the same update (see
/// VoxelBackend); the dense block needs 6 bytes per voxel of the box spanned by the columns.
/// The column of a cell is the voxels over the cell centre from z = 0 up, ceil(max_height_m /
/// resolution_m) of them (so its top can overshoot max_height_m by less than one voxel); a voxel
/// votes -1 if its log-odds is < l_free, +1 if > l_occ, else 0 (unknown voxels also vote 0). The
/// column then gives the height and cost as in column_height. A surface at height z lies in voxel
/// floor(z / resolution_m), whose top boundary is the estimate: heights are biased up by (0, 1]
/// voxel. Note that with the defaults one hit gives log-odds logit(0.7) = 0.847 < l_occ, so a voxel
/// votes occupied only once at least two clouds have hit it (2 hits and at most 2 misses: 0.88),
/// while one miss, logit(0.4) = -0.405 < l_free, already votes free. Throws std::invalid_argument
/// naming the field and value for: cols or rows < 1; size_x_m, size_y_m, resolution_m, max_height_m
/// not finite and > 0; l_free, l_occ not finite or l_free >= l_occ; prob_hit not in (0.5, 1);
/// prob_miss not in (0, 0.5); max_range_m not > 0 (it may be infinite); a column of more than 32768
/// voxels (OctoMap's key range); a cell centre outside OctoMap's key range; a dense block of more
/// than 2^30 voxels; a non-finite sensor_origin.
HeightMeasurement heights_from_clouds(const std::vector<Cloud>& clouds, const HeightGridSpec& spec,
                                      const VoxelVoteParams& params);

/// Default floor of the stereo variance: (half the default voxel edge)^2 = (0.002 m)^2.
inline constexpr double kDefaultMinStereoVarianceM2 = 0.25 * 0.004 * 0.004;

/// Stereo measurement variance R1 = cost * sigma1_m^2 (thesis section "Height from the clouds"),
/// floored at min_variance_m2. The floor exists because a perfectly consistent column has cost 0,
/// which would make R1 = 0: the Kalman filter would then treat the height as exact (gain 1, and
/// variance 0 for good, so no later measurement could move it), although the height is still
/// quantised to the voxel boundaries (a uniform error over one voxel of edge r has variance
/// r^2 / 12, which (r / 2)^2 bounds from above). Pass (0.5 * resolution_m)^2 for a resolution other
/// than the default. Throws std::invalid_argument for cost not in [0, 1], sigma1_m not finite and
/// > 0, or min_variance_m2 not finite and > 0.
double stereo_variance(double cost, double sigma1_m,
                       double min_variance_m2 = kDefaultMinStereoVarianceM2);

}  // namespace tabletop::maps
