#include "tabletop/maps/height_map.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <octomap/OcTree.h>

#include "tabletop/core/parallel.hpp"

namespace tabletop::maps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
// Voxels of the dense backend's block (4 + 2 bytes each): 6 GB at most.
constexpr std::size_t kMaxDenseVoxels = std::size_t{1} << 30;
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
  if (p.threads < 1) bad(kFn, "params.threads", "must be >= 1", p.threads);
}

// ---- The voxel log-odds over the voted columns.
//
// Both backends produce the log-odds of every voxel of the key box that the columns read (NaN for
// a voxel no ray touched, i.e. an OctoMap node that does not exist).
struct KeyBox {
  int lo[3] = {0, 0, 0};  // inclusive OctoMap keys
  int hi[3] = {-1, -1, -1};
  std::size_t n(int axis) const { return static_cast<std::size_t>(hi[axis] - lo[axis] + 1); }
  std::size_t size() const { return n(0) * n(1) * n(2); }
  bool contains(const octomap::OcTreeKey& k) const {
    for (int a = 0; a < 3; ++a)
      if (k[a] < lo[a] || k[a] > hi[a]) return false;
    return true;
  }
  // z fastest, so a column is contiguous.
  std::size_t index(int kx, int ky, int kz) const {
    return (static_cast<std::size_t>(ky - lo[1]) * n(0) + static_cast<std::size_t>(kx - lo[0])) *
               n(2) +
           static_cast<std::size_t>(kz - lo[2]);
  }
  std::size_t index(const octomap::OcTreeKey& k) const { return index(k[0], k[1], k[2]); }
};

// The keys of the voted voxels: the cell centres' x and y keys and the column's z keys.
struct ColumnKeys {
  std::vector<int> x, y, z;
  KeyBox box;
};

ColumnKeys column_keys(const octomap::OcTree& tree, const HeightGridSpec& spec,
                       const VoxelVoteParams& p, int column_voxels) {
  constexpr const char* kFn = "heights_from_clouds";
  ColumnKeys out;
  const auto key_of = [&](double coord, const char* what) {
    octomap::key_type key = 0;
    if (!tree.coordToKeyChecked(coord, key))
      bad(kFn, what, "is outside OctoMap's key range", coord);
    return static_cast<int>(key);
  };
  const double dx = spec.size_x_m / spec.cols;
  const double dy = spec.size_y_m / spec.rows;
  for (int w = 0; w < spec.cols; ++w) out.x.push_back(key_of((w + 0.5) * dx, "spec.size_x_m"));
  for (int v = 0; v < spec.rows; ++v) out.y.push_back(key_of((v + 0.5) * dy, "spec.size_y_m"));
  // The voxel centre, so rounding cannot pick the neighbour across a boundary.
  for (int k = 0; k < column_voxels; ++k)
    out.z.push_back(key_of((k + 0.5) * p.resolution_m, "params.max_height_m"));
  const std::vector<int>* axes[3] = {&out.x, &out.y, &out.z};
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = std::minmax_element(axes[a]->begin(), axes[a]->end());
    out.box.lo[a] = *lo;
    out.box.hi[a] = *hi;
  }
  return out;
}

octomap::point3d to_point3d(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// OctoMap's own backend: insertPointCloud into the octree, then the leaves of the key box.
std::vector<float> log_odds_octomap(octomap::OcTree& tree, const std::vector<Cloud>& clouds,
                                    const VoxelVoteParams& p, const KeyBox& box) {
  for (const Cloud& cloud : clouds) {
    octomap::Pointcloud scan;
    scan.reserve(cloud.points.size());
    for (const Eigen::Vector3f& q : cloud.points) {
      if (q.allFinite()) scan.push_back(q.x(), q.y(), q.z());
    }
    // Lazy evaluation defers the inner nodes' occupancy to one pass after all scans; the
    // leaves, which the votes read, get the same updates.
    tree.insertPointCloud(scan, to_point3d(cloud.sensor_origin), p.max_range_m,
                          /*lazy_eval=*/true);
  }
  tree.updateInnerOccupancy();
  std::vector<float> out(box.size(), kNaNf);
  for (int ky = box.lo[1]; ky <= box.hi[1]; ++ky)
    for (int kx = box.lo[0]; kx <= box.hi[0]; ++kx)
      for (int kz = box.lo[2]; kz <= box.hi[2]; ++kz) {
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(kx),
                                     static_cast<octomap::key_type>(ky),
                                     static_cast<octomap::key_type>(kz));
        if (const octomap::OcTreeNode* node = tree.search(key))
          out[box.index(kx, ky, kz)] = node->getLogOdds();
      }
  return out;
}

// A key is at most this many voxels past the ray's end key: OctoMap's walk stops in the voxel
// holding the end point up to the rounding of its accumulated step distances.
constexpr int kRayEndSlack = 2;

// Whether no key of OctoMap's ray from a to b can fall in the box: along every axis the walk's
// keys are monotone from a's key to (within the slack) b's key, so if both lie beyond the same
// face of the box, every key does.
bool ray_misses(const octomap::OcTreeKey& a, const octomap::OcTreeKey& b, const KeyBox& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (a[axis] > box.hi[axis] && b[axis] > box.hi[axis] + kRayEndSlack) return true;
    if (a[axis] < box.lo[axis] && b[axis] + kRayEndSlack < box.lo[axis]) return true;
  }
  return false;
}

// OctoMap's computeRayKeys (OcTreeBaseImpl.hxx: Amanatides & Woo's walk), step for step with the
// same float and double arithmetic, calling visit(kx, ky, kz) only for the keys inside the box,
// and stopping once the walk has passed the box along the axis it moves on (keys are monotone
// along every axis, so no later key can be inside). The keys visited are therefore exactly those
// of OctoMap's ray that lie in the box (tested against the octree). Both keys must be valid.
template <class Visit>
void walk_ray_in_box(const octomap::OcTree& tree, const octomap::point3d& origin,
                     const octomap::point3d& end, const octomap::OcTreeKey& key_origin,
                     const octomap::OcTreeKey& key_end, const KeyBox& box, Visit&& visit) {
  if (key_origin == key_end) return;
  int key[3] = {key_origin[0], key_origin[1], key_origin[2]};
  const int last[3] = {key_end[0], key_end[1], key_end[2]};
  const auto inside = [&] {
    return key[0] >= box.lo[0] && key[0] <= box.hi[0] && key[1] >= box.lo[1] &&
           key[1] <= box.hi[1] && key[2] >= box.lo[2] && key[2] <= box.hi[2];
  };
  if (inside()) visit(key[0], key[1], key[2]);
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  const double resolution = tree.getResolution();
  int step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    step[i] = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
    if (step[i] != 0) {
      double border = tree.keyToCoord(key_origin[i]);
      border += static_cast<float>(step[i] * resolution * 0.5);
      t_max[i] = (border - origin(i)) / direction(i);
      t_delta[i] = resolution / std::fabs(direction(i));
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  while (true) {
    // OctoMap's choice, ties included: t0 < t1 ? (t0 < t2 ? 0 : 2) : (t1 < t2 ? 1 : 2), written
    // without branches (the choice is unpredictable, so branches would mostly mispredict).
    const int a = t_max[0] < t_max[1] ? 0 : 1;
    const int dim = t_max[a] < t_max[2] ? a : 2;
    key[dim] += step[dim];
    t_max[dim] += t_delta[dim];
    if (key[0] == last[0] && key[1] == last[1] && key[2] == last[2]) return;
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) return;
    if ((step[dim] > 0 && key[dim] > box.hi[dim]) || (step[dim] < 0 && key[dim] < box.lo[dim]))
      return;
    if (inside()) visit(key[0], key[1], key[2]);
  }
}

// The dense backend: OctoMap's update of insertPointCloud (computeUpdate without a bounding box,
// then updateNode per key) on the voxels of the key box only. The free keys of a point are
// the in-box keys of OctoMap's computeRayKeys (walk_ray_in_box); within one cloud a voxel is
// updated at most once, as a hit if it holds an end point, else as a miss; an update adds
// prob_hit_log or prob_miss_log to the log-odds (0 for a new node) and clamps to OctoMap's
// thresholds (updateNodeLogOdds). Voxels outside the box never influence a vote, so the result
// equals log_odds_octomap's on every voxel.
std::vector<float> log_odds_dense(const octomap::OcTree& tree, const std::vector<Cloud>& clouds,
                                  const VoxelVoteParams& p, const KeyBox& box) {
  const float hit = tree.getProbHitLog();
  const float miss = tree.getProbMissLog();
  const float lo = tree.getClampingThresMinLog();
  const float hi = tree.getClampingThresMaxLog();
  const std::size_t n = box.size();
  std::vector<float> log_odds(n, kNaNf);
  std::vector<std::uint8_t> free_flag(n), occ_flag(n);
  const int threads = std::max(1, p.threads);
  for (const Cloud& cloud : clouds) {
    const octomap::point3d origin = to_point3d(cloud.sensor_origin);
    octomap::OcTreeKey origin_key;
    const bool origin_ok = tree.coordToKeyChecked(origin, origin_key);
    const std::size_t points = cloud.points.size();
    // Blocks of points dealt round-robin: ray lengths vary across the image, so contiguous
    // halves would leave one thread idle.
    const std::size_t block = 256, blocks = (points + block - 1) / block;
    parallel_for(static_cast<std::size_t>(threads), threads, [&](std::size_t t) {
      for (std::size_t b = t; b < blocks; b += static_cast<std::size_t>(threads))
        for (std::size_t i = b * block; i < std::min(points, (b + 1) * block); ++i) {
          const Eigen::Vector3f& q = cloud.points[i];
          if (!q.allFinite()) continue;
          const octomap::point3d point(q.x(), q.y(), q.z());
          octomap::point3d ray_end = point;
          const bool in_range = (point - origin).norm() <= p.max_range_m;
          if (in_range) {
            octomap::OcTreeKey key;
            if (tree.coordToKeyChecked(point, key) && box.contains(key)) {
              std::atomic_ref<std::uint8_t>(occ_flag[box.index(key)])
                  .store(1, std::memory_order_relaxed);
            }
          } else {
            ray_end = origin + (point - origin).normalized() * static_cast<float>(p.max_range_m);
          }
          octomap::OcTreeKey end_key;
          if (!origin_ok || !tree.coordToKeyChecked(ray_end, end_key)) continue;  // no free keys
          if (ray_misses(origin_key, end_key, box)) continue;
          walk_ray_in_box(tree, origin, ray_end, origin_key, end_key, box,
                          [&](int kx, int ky, int kz) {
                            std::atomic_ref<std::uint8_t>(free_flag[box.index(kx, ky, kz)])
                                .store(1, std::memory_order_relaxed);
                          });
        }
    });
    // Apply this cloud's updates and clear its flags, a slice of the block per thread.
    const std::size_t slice = (n + threads - 1) / threads;
    parallel_for(static_cast<std::size_t>(threads), threads, [&](std::size_t t) {
      for (std::size_t v = t * slice; v < std::min(n, (t + 1) * slice); ++v) {
        if (!occ_flag[v] && !free_flag[v]) continue;
        float& l = log_odds[v];
        if (std::isnan(l)) l = 0.0f;
        l += occ_flag[v] ? hit : miss;
        if (l < lo) {
          l = lo;
        } else if (l > hi) {
          l = hi;
        }
        occ_flag[v] = 0;
        free_flag[v] = 0;
      }
    });
  }
  return log_odds;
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

namespace {

// The log-odds of the voted voxels in the key box (column_log_odds without the reordering).
struct BlockLogOdds {
  ColumnKeys keys;
  int column_voxels = 0;
  std::vector<float> log_odds;
  float at(int w, int v, int k) const {
    return log_odds[keys.box.index(keys.x[w], keys.y[v], keys.z[k])];
  }
};

BlockLogOdds block_log_odds(const std::vector<Cloud>& clouds, const HeightGridSpec& spec,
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
  const ColumnKeys keys = column_keys(tree, spec, params, column_voxels);
  if (params.backend == VoxelBackend::kDense && keys.box.size() > kMaxDenseVoxels) {
    bad(kFn, "the dense voxel block (cols x rows x column voxels)",
        "must have at most " + std::to_string(kMaxDenseVoxels) +
            " voxels (use the OctoMap backend: height-maps key votes.backend: octomap)",
        keys.box.size());
  }
  std::vector<float> log_odds = params.backend == VoxelBackend::kDense
                                    ? log_odds_dense(tree, clouds, params, keys.box)
                                    : log_odds_octomap(tree, clouds, params, keys.box);

  return {keys, column_voxels, std::move(log_odds)};
}

}  // namespace

ColumnLogOdds column_log_odds(const std::vector<Cloud>& clouds, const HeightGridSpec& spec,
                              const VoxelVoteParams& params) {
  const BlockLogOdds block = block_log_odds(clouds, spec, params);
  const int column_voxels = block.column_voxels;
  ColumnLogOdds out;
  out.cols = spec.cols;
  out.rows = spec.rows;
  out.voxels = column_voxels;
  out.log_odds.resize(static_cast<std::size_t>(spec.cols) * spec.rows * column_voxels);
  std::size_t i = 0;
  for (int v = 0; v < spec.rows; ++v)
    for (int w = 0; w < spec.cols; ++w)
      for (int k = 0; k < column_voxels; ++k) out.log_odds[i++] = block.at(w, v, k);
  return out;
}

HeightMeasurement heights_from_clouds(const std::vector<Cloud>& clouds, const HeightGridSpec& spec,
                                      const VoxelVoteParams& params) {
  const BlockLogOdds columns = block_log_odds(clouds, spec, params);
  const int column_voxels = columns.column_voxels;
  HeightMeasurement out;
  out.cols = spec.cols;
  out.rows = spec.rows;
  const std::size_t cells = static_cast<std::size_t>(spec.cols) * spec.rows;
  out.height_m.assign(cells, kNaN);
  out.cost.assign(cells, kNaN);
  out.voters.assign(cells, 0);
  out.measured.assign(cells, 0);

  std::vector<int> votes(static_cast<std::size_t>(column_voxels), 0);
  for (int v = 0; v < spec.rows; ++v) {
    for (int w = 0; w < spec.cols; ++w) {
      for (int k = 0; k < column_voxels; ++k) {
        // NaN (no node) compares false both ways: vote 0.
        const float l = columns.at(w, v, k);
        votes[static_cast<std::size_t>(k)] = l < params.l_free ? -1 : (l > params.l_occ ? 1 : 0);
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
