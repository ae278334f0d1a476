#pragma once
// Seeded 3D table-top scenes (thesis ch. 4.2): boxes and upright cylinders standing on a table,
// with random size, aspect ratio, position and orientation within household-object ranges;
// overlaps allowed. The ground-truth height of any point, a sampled height map, and an exact
// analytic ray caster, the geometry behind the simulated sensors.
//
// Table frame (every coordinate here) [m]: x and y on the table surface, z up; the table top is
// the plane z = 0 and spans [0, table_size_x_m] x [0, table_size_y_m]. Objects stand on it.
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/rng.hpp"

namespace tabletop::synth {

/// RayHit::object_id of the table surface.
inline constexpr int kTableId = -1;

/// A box standing on the table: its bottom face lies on z = 0 (z = Object3D::base_m when stacked).
struct Box3D {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();  // centre of the footprint [m]
  double yaw_rad = 0.0;  // angle of the box's x axis from the table's +x axis, about +z
  // Full side lengths [m]: x and y along the box's own axes, z = height.
  Eigen::Vector3d size_m = Eigen::Vector3d::Constant(0.1);
};

/// An upright cylinder standing on the table: its axis is vertical, its bottom cap on z = 0.
struct Cylinder3D {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();  // axis position [m]
  double radius_m = 0.05;
  double height_m = 0.1;
};

/// One object of a scene: a tagged struct rather than a std::variant so that scenes are plain
/// aggregates that are easy to build by hand. Only the member named by `kind` is meaningful.
struct Object3D {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  Box3D box;            // the geometry when kind == kBox
  Cylinder3D cylinder;  // the geometry when kind == kCylinder
  int id = 0;           // >= 0; generate_scene3d sets it to the index in Scene3D::objects
  // Height of the bottom face above the table [m]: 0 for an object standing on the table (every
  // generate_scene3d object), the top of the object below for one stacked on another. The
  // geometry (Box3D, Cylinder3D) is then described from that base up.
  double base_m = 0.0;

  static Object3D make_box(const Box3D& box, int id);
  static Object3D make_cylinder(const Cylinder3D& cylinder, int id);

  /// Height of the top face above the table [m]: base_m plus the object's height.
  double top_height_m() const;
  /// Whether the footprint (boundary included) contains the table point (x, y) [m].
  bool covers(double x, double y) const;
  /// Half side lengths of the footprint's axis-aligned bounding rectangle [m].
  Eigen::Vector2d half_extents_xy() const;
  /// The footprint's centre (a box's centre, a cylinder's axis) [m], and setting it.
  Eigen::Vector2d center_xy() const;
  void set_center_xy(const Eigen::Vector2d& center_xy);
};

/// Scene generator parameters. The defaults are the household-object ranges of the thesis's
/// synthetic scenes (a 1 m x 1 m table with ten objects): heights from a flat pack (5 cm) to a
/// bottle (30 cm); cylinder radii of cups, cans and bottles (3-6 cm); box sides from a small pack
/// (4 cm) to a cereal box (20 cm).
struct Scene3DParams {
  double table_size_x_m = 1.0;
  double table_size_y_m = 1.0;
  int objects = 10;
  double p_cylinder = 0.5;  // probability that an object is a cylinder (else a box)
  double min_height_m = 0.05;
  double max_height_m = 0.30;
  double min_radius_m = 0.03;  // cylinders
  double max_radius_m = 0.06;
  double min_side_m = 0.04;  // both footprint sides of a box lie in [min_side_m, max_side_m]
  double max_side_m = 0.20;
  double max_aspect = 3.0;  // box footprint: longer side / shorter side <= max_aspect
  double margin_m = 0.05;   // every footprint keeps this distance from the table edges
};

struct Scene3D {
  double table_size_x_m = 1.0;
  double table_size_y_m = 1.0;
  std::vector<Object3D> objects;

  /// Ground-truth height at the table point (x, y) [m]: the highest top of the objects whose
  /// footprint covers it, 0 where none does (also off the table, which no generated object
  /// reaches).
  double height_at(double x, double y) const;
};

/// Throws std::invalid_argument (naming the field) for the inconsistent ranges generate_scene3d
/// rejects.
void validate_scene3d_params(const Scene3DParams& params);

/// Draws one object's kind, height and size (and a box's yaw) exactly as generate_scene3d does
/// for each of its objects (the same draws in the same order), centred at the table origin, with
/// Object3D::id = id. The params are not validated here (see validate_scene3d_params).
Object3D draw_object3d(const Scene3DParams& params, int id, Rng& rng);

/// Draws a scene. Per object, in this order: the kind (cylinder with probability p_cylinder);
/// the height uniform in [min_height_m, max_height_m]; a cylinder's radius uniform in
/// [min_radius_m, max_radius_m], or a box's longer side a uniform in [min_side_m, max_side_m],
/// its aspect uniform in [1, min(max_aspect, a / min_side_m)] and its yaw uniform in [0, pi); then
/// the centre uniform over the positions that keep the whole footprint at least margin_m inside
/// the table (its y drawn before its x). Throws std::invalid_argument for an inconsistent range or
/// a table too small to hold the largest possible object within the margin.
Scene3D generate_scene3d(const Scene3DParams& params, Rng& rng);

/// Ground-truth height map: cell (w, v) holds scene.height_at at its centre
/// ((w + 0.5) * table_size_x_m / cols, (v + 0.5) * table_size_y_m / rows); index = v * cols + w.
std::vector<double> height_map(const Scene3D& scene, int cols, int rows);

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();       // table frame [m]
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // any non-zero length; normalised inside
};

struct RayHit {
  bool hit = false;
  double t = 0.0;  // distance from the origin along the normalised direction [m]
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // origin + t * direction.normalized()
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward unit normal of the surface hit
  int object_id = kTableId;                          // Object3D::id, or kTableId for the table
};

/// Nearest surface the ray enters within max_range_m [m] (+infinity allowed), by exact analytic
/// intersection: boxes by the slab method in the box frame, cylinders by their side (a quadratic)
/// and caps, the table as the plane z = 0 bounded by its rectangle and seen from either side (an
/// opaque plate). Surfaces count only where the ray enters them at t >= 0: a ray starting inside
/// an object does not see that object, and a ray starting on the table plane does not see the
/// table. A ray that meets nothing returns hit = false. Boundaries (edges, the table rim) count as
/// hits. On a tie between surfaces the earlier object in Scene3D::objects wins, an object wins
/// over the table seen from above (where a side meets the table) and the table seen from below
/// wins over an object's bottom face (the plate hides it). Throws std::invalid_argument for a zero
/// or non-finite direction, a non-finite origin or max_range_m <= 0 (NaN included).
RayHit cast_ray(const Scene3D& scene, const Ray& ray, double max_range_m);

}  // namespace tabletop::synth
