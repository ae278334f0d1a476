#include "tabletop/maps/height_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <octomap/OcTree.h>

namespace tabletop::maps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A column of max_height_m / resolution_m voxels within this many voxels of an integer has that
// integer count: 0.5 / 0.004 is 125 up to rounding, not 126.
constexpr double kVoxelCountTolerance = 1e-9;
// Voxels of non-negative height OctoMap can address: keys are 16 bits centred on the origin.
constexpr int kMaxColumnVoxels = 32768;

template <typename T>
[[noreturn]] void bad(const char* fn, const std::string& field, const std::string& rule,
                      const T& value) {
  std::ostringstream s;
  s.precision(17);
  s << fn << ": " << field << " " << rule << ", got " << value;
  throw std::invalid_argument(s.str());
}

std::string num(double value) {
  std::ostringstream s;
  s.precision(17);
  s << value;
  return s.str();
}

void require_positive_finite(const char* fn, const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) bad(fn, field, "must be finite and > 0", value);
}

void validate(const HeightGridSpec& spec, const VoxelVoteParams& p) {
  constexpr const char* kFn = "heights_from_clouds";
  if (spec.cols < 1) bad(kFn, "spec.cols", "must be >= 1", spec.cols);
  if (spec.rows < 1) bad(kFn, "spec.rows", "must be >= 1", spec.rows);
  require_positive_finite(kFn, "spec.size_x_m", spec.size_x_m);
  require_positive_finite(kFn, "spec.size_y_m", spec.size_y_m);
  require_positive_finite(kFn, "params.resolution_m", p.resolution_m);
  require_positive_finite(kFn, "params.max_height_m", p.max_height_m);
  if (!std::isfinite(p.l_free)) bad(kFn, "params.l_free", "must be finite", p.l_free);
  if (!std::isfinite(p.l_occ)) bad(kFn, "params.l_occ", "must be finite", p.l_occ);
  if (!(p.l_free < p.l_occ)) {
    bad(kFn, "params.l_free", "must be < params.l_occ = " + num(p.l_occ), p.l_free);
  }
  if (!(p.prob_hit > 0.5 && p.prob_hit < 1.0))
    bad(kFn, "params.prob_hit", "must be in (0.5, 1)", p.prob_hit);
  if (!(p.prob_miss > 0.0 && p.prob_miss < 0.5))
    bad(kFn, "params.prob_miss", "must be in (0, 0.5)", p.prob_miss);
  if (!(p.max_range_m > 0.0)) bad(kFn, "params.max_range_m", "must be > 0", p.max_range_m);
}

}  // namespace

ColumnHeight column_height(const std::vector<int>& votes_bottom_up, double voxel_m) {
  constexpr const char* kFn = "column_height";
  require_positive_finite(kFn, "voxel_m", voxel_m);
  int total = 0;
  int voters = 0;
  for (std::size_t k = 0; k < votes_bottom_up.size(); ++k) {
    const int vote = votes_bottom_up[k];
    if (vote < -1 || vote > 1) {
      bad(kFn, "votes_bottom_up[" + std::to_string(k) + "]", "must be -1, 0 or +1", vote);
    }
    total += vote;
    voters += vote != 0 ? 1 : 0;
  }
  ColumnHeight out;
  if (voters == 0) return out;
  // c*(h_j) = total - 2 * below_j, so the best boundaries have the largest prefix sum below_j.
  // Above top_occ (the top of the highest occupied voxel) the prefix sum cannot grow, so a best
  // boundary lies in [0, top_occ]; the non-strict comparison keeps the highest one there.
  std::size_t top_occ = 0;
  for (std::size_t k = 0; k < votes_bottom_up.size(); ++k) {
    if (votes_bottom_up[k] == 1) top_occ = k + 1;
  }
  int below = 0;
  int best_below = 0;
  std::size_t best_j = 0;
  for (std::size_t j = 1; j <= top_occ; ++j) {
    below += votes_bottom_up[j - 1];
    if (below >= best_below) {
      best_below = below;
      best_j = j;
    }
  }
  const int best_cost = total - 2 * best_below;  // in [-voters, 0]
  out.height_m = static_cast<double>(best_j) * voxel_m;
  out.cost = static_cast<double>(best_cost) / voters + 1.0;
  out.voters = voters;
  return out;
}

HeightMeasurement heights_from_clouds(const std::vector<Cloud>& clouds, const HeightGridSpec& spec,
                                      const VoxelVoteParams& params) {
  constexpr const char* kFn = "heights_from_clouds";
  validate(spec, params);
  const double voxel_count =
      std::ceil(params.max_height_m / params.resolution_m - kVoxelCountTolerance);
  if (voxel_count > kMaxColumnVoxels) {
    bad(kFn, "params.max_height_m / params.resolution_m",
        "must need at most " + std::to_string(kMaxColumnVoxels) + " voxels", voxel_count);
  }
  const int column_voxels = std::max(1, static_cast<int>(voxel_count));
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    if (!clouds[i].sensor_origin.allFinite()) {
      bad(kFn, "clouds[" + std::to_string(i) + "].sensor_origin", "must be finite",
          clouds[i].sensor_origin.transpose());
    }
  }

  octomap::OcTree tree(params.resolution_m);
  tree.setProbHit(params.prob_hit);
  tree.setProbMiss(params.prob_miss);
  for (const Cloud& cloud : clouds) {
    octomap::Pointcloud scan;
    scan.reserve(cloud.points.size());
    for (const Eigen::Vector3f& p : cloud.points) {
      if (p.allFinite()) scan.push_back(p.x(), p.y(), p.z());
    }
    const octomap::point3d origin(static_cast<float>(cloud.sensor_origin.x()),
                                  static_cast<float>(cloud.sensor_origin.y()),
                                  static_cast<float>(cloud.sensor_origin.z()));
    // Lazy evaluation defers the inner nodes' occupancy to one pass after all scans; the
    // leaves, which the votes read, get the same updates.
    tree.insertPointCloud(scan, origin, params.max_range_m, /*lazy_eval=*/true);
  }
  tree.updateInnerOccupancy();

  HeightMeasurement out;
  out.cols = spec.cols;
  out.rows = spec.rows;
  const std::size_t cells = static_cast<std::size_t>(spec.cols) * spec.rows;
  out.height_m.assign(cells, kNaN);
  out.cost.assign(cells, kNaN);
  out.voters.assign(cells, 0);
  out.measured.assign(cells, 0);

  const double dx = spec.size_x_m / spec.cols;
  const double dy = spec.size_y_m / spec.rows;
  std::vector<int> votes(static_cast<std::size_t>(column_voxels), 0);
  for (int v = 0; v < spec.rows; ++v) {
    for (int w = 0; w < spec.cols; ++w) {
      const double x = (w + 0.5) * dx;
      const double y = (v + 0.5) * dy;
      for (int k = 0; k < column_voxels; ++k) {
        int vote = 0;
        octomap::OcTreeKey key;
        // The voxel centre, so rounding cannot pick the neighbour across a boundary.
        if (tree.coordToKeyChecked(x, y, (k + 0.5) * params.resolution_m, key)) {
          if (const octomap::OcTreeNode* node = tree.search(key)) {
            const double log_odds = node->getLogOdds();
            if (log_odds < params.l_free) {
              vote = -1;
            } else if (log_odds > params.l_occ) {
              vote = 1;
            }
          }
        }
        votes[static_cast<std::size_t>(k)] = vote;
      }
      const ColumnHeight column = column_height(votes, params.resolution_m);
      if (!column.measured()) continue;
      const std::size_t i = static_cast<std::size_t>(v) * spec.cols + w;
      out.height_m[i] = column.height_m;
      out.cost[i] = column.cost;
      out.voters[i] = column.voters;
      out.measured[i] = 1;
    }
  }
  return out;
}

double stereo_variance(double cost, double sigma1_m, double min_variance_m2) {
  constexpr const char* kFn = "stereo_variance";
  if (!(cost >= 0.0 && cost <= 1.0)) bad(kFn, "cost", "must be in [0, 1]", cost);
  require_positive_finite(kFn, "sigma1_m", sigma1_m);
  require_positive_finite(kFn, "min_variance_m2", min_variance_m2);
  return std::max(cost * sigma1_m * sigma1_m, min_variance_m2);
}

}  // namespace tabletop::maps
