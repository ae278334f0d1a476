#pragma once
// Coloured table-top scenes for segment entropy (thesis ch. 5.4): 2-4 of study 3's boxes and
// cylinders in the hard placements of the thesis -- next to, in front of and on top of one
// another, touching within a few millimetres, optionally in similar colours -- each object with
// a hue and a textured variation of it. And each object alone in a given orientation. The
// geometry is a Scene3D (so study 3's stereo camera renders it); the colours are drawn per point
// of a rendered cloud.
//
// Table frame as Scene3D: x away from the head (which stands at x < 0, see stereo_camera.hpp),
// y to the side, z up [m]. "Next to" is along y (side by side as the camera sees them), "in front
// of" along -x (nearer the camera), "on top of" along z.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"
#include "tabletop/core/placement.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/synth/scene3d.hpp"

namespace tabletop::synth {

using tabletop::Placement;

/// An object's colour model: HSV hue [deg], saturation and value in [0, 1], and its texture: the
/// hue varies by texture_deg * sin(2 pi (d . p) / texture_period_m) along the object's own
/// direction d (a unit vector in the object's frame).
struct ObjectColour {
  double hue_deg = 0;
  double saturation = 0.7;
  double value = 0.7;
  double texture_deg = 0;
  double texture_period_m = 0.03;
  Eigen::Vector3d texture_direction = Eigen::Vector3d::UnitX();
};

struct ColouredSceneParams {
  Scene3DParams shapes;  // object size ranges and table (its `objects` is not used)
  int min_objects = 2;
  int max_objects = 4;
  // Placements each added object draws from, uniformly.
  std::vector<Placement> placements = {Placement::kNextTo, Placement::kInFrontOf,
                                       Placement::kOnTopOf};
  double max_gap_m = 0.004;          // touching objects: gap uniform in [0, max_gap_m] [m]
  double max_stack_height_m = 0.40;  // a stack's top may not exceed this [m]
  bool similar_colours = false;      // every hue within similar_hue_deg of the first object's
  double similar_hue_deg = 20;
  double min_saturation = 0.45, max_saturation = 0.9;
  double min_value = 0.45, max_value = 0.9;
  double texture_deg = 10;         // amplitude of each object's hue texture [deg]
  double texture_period_m = 0.03;  // [m]
  double hue_noise_deg = 3;        // per-point hue noise [deg] (sensor noise)
  double value_noise = 0.03;       // per-point value noise
  ObjectColour table{30, 0.15, 0.55, 0, 0.03, Eigen::Vector3d::UnitX()};  // the table's colour
  int attempts = 60;  // placements tried per object before it is left out
};

/// Throws std::invalid_argument naming the field for an invalid value.
void validate(const ColouredSceneParams& params);

/// Object b was placed relative to object a (ids).
struct Relation {
  int a = 0, b = 0;
  Placement placement = Placement::kNextTo;
  double gap_m = 0;
};

struct ColouredScene {
  Scene3D scene;
  std::vector<ObjectColour> colours;  // per object, by Object3D::id (= index)
  std::vector<Relation> relations;    // one per object after the first
  ObjectColour table;
  int requested_objects = 0;  // drawn count; scene.objects may hold fewer (no room)
};

/// Draws a scene: the number of objects uniform in [min, max]; the first object's shape by
/// draw_object3d, centred uniformly in the middle fifth of the table; every further object a new
/// shape placed against a uniformly chosen earlier object by a uniformly chosen placement: next
/// to (either side along y) or in front of (along -x) at a gap uniform in [0, max_gap_m] from
/// its footprint (found by bisection on the footprints' distance, cylinders as 64-gons), shifted
/// across the contact by up to half the smaller footprint's smallest half extent; only an anchor
/// standing on the table takes these. On top of: standing on the anchor's top (an anchor with
/// nothing on it yet), centred within 1 cm, its drawn footprint shrunk until it fits inside the
/// anchor's (not below 3 cm across) and its height cut to max_stack_height_m. A placement that
/// overlaps another object, leaves the table margin or is too high is drawn again (shape and
/// all), at most `attempts` times; then the scene ends with the objects placed so far. Colours:
/// hues uniform (or within similar_hue_deg of the first), saturation and value uniform in their
/// ranges, the texture direction uniform on the sphere.
ColouredScene generate_coloured_scene(const ColouredSceneParams& params, Rng& rng);

/// Object `object` of `source` alone at the table's centre, standing on the table, turned by
/// yaw_rad about its vertical axis (a box's yaw and every texture direction turn), with its
/// colour; id 0.
ColouredScene single_object_scene(const ColouredScene& source, int object, double yaw_rad);

/// The colour of every point (table frame) seen on object object_id[i] (an Object3D id; the
/// table for kTableId or any negative id): the object's hue with its texture at the point
/// (relative to the object's centre, in its frame), hue noise N(0, hue_noise_deg^2) and value
/// noise N(0, value_noise^2), one pair of draws per point in order, converted from HSV.
std::vector<Rgb> point_colours(const ColouredScene& scene, const ColouredSceneParams& params,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<int>& object_id, Rng& rng);

/// HSV (hue in degrees, any value; s, v clamped to [0, 1]) to 8-bit RGB (rounded).
Rgb hsv_to_rgb(double hue_deg, double saturation, double value);

/// Distance between two footprints on the table (0 when they overlap) [m].
double footprint_distance(const Object3D& a, const Object3D& b);

}  // namespace tabletop::synth
