#pragma once
// Procedural household objects as closed triangle meshes in the object frame: standing on the
// table plane z = 0, centred on the z axis, faces counter-clockwise seen from outside, units
// metres. Ground truth for the shape-completion study, alongside the scanned meshes read by io/.
// Bad dimensions throw std::invalid_argument naming the function, field and value.
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/mesh.hpp"

namespace tabletop::synth {

/// A box of the given edge lengths.
TriangleMesh box_mesh(double size_x_m, double size_y_m, double size_z_m);

/// A solid of revolution about z: the profile (r, z) runs from the axis (r = 0) at its first
/// point to the axis at its last, with the solid on its left (so up the outside of an object,
/// e.g. (0, 0), (R, 0), (R, H), (0, H) is a cylinder); `segments` sectors around the axis.
/// Needs at least 3 points, r >= 0, r = 0 exactly at both ends and nowhere else, segments >= 3.
TriangleMesh revolved_mesh(const std::vector<Eigen::Vector2d>& profile_rz, int segments);

/// A closed cylinder (a can).
TriangleMesh cylinder_mesh(double radius_m, double height_m, int segments = 48);

/// A bottle: a cylindrical body up to body_height_m, a conical shoulder to the neck radius over
/// shoulder_height_m, then a cylindrical neck to height_m.
TriangleMesh bottle_mesh(double body_radius_m, double neck_radius_m, double body_height_m,
                         double shoulder_height_m, double height_m, int segments = 48);

/// A hollow cup: outer radius, wall and bottom thickness, height; open at the top (the rim is a
/// flat annulus), so the mesh is still closed (the wall is a solid of revolution).
TriangleMesh cup_mesh(double outer_radius_m, double wall_m, double bottom_m, double height_m,
                      int segments = 48);

/// A cup with a handle: a half torus of tube radius handle_tube_m in the x-z plane on the +x
/// side, its centre line a half circle of radius handle_radius_m about (outer radius - wall / 2,
/// 0, height / 2), so both ends end inside the wall (closed by caps there; the handle and the
/// cup are two closed shells that overlap inside the wall).
TriangleMesh mug_mesh(double outer_radius_m, double wall_m, double bottom_m, double height_m,
                      double handle_radius_m, double handle_tube_m, int segments = 48);

/// The object turned on its side (90 degrees about x), resting on z = 0 and centred in x, y:
/// "lying" variants of the standing shapes.
TriangleMesh lying(const TriangleMesh& standing);

}  // namespace tabletop::synth
