#include "shape_completion/options.hpp"

namespace tabletop::studies::shape_completion {
namespace {

using O = Options;

void declare(OptionSchema<O>& s) {
  objects::add_objects_key(s, &O::objects);
  s.add("orientations_deg", {-360, 360},
        "Turns of each object about the vertical; 0 puts its longest footprint axis parallel to "
        "the image plane.",
        &O::orientations_deg);
  objects::add_view_keys(s, &O::view);
  s.add_choice("symmetry.searches", {"shift", "shift_orientation"},
               "Searches compared: the shift only (alpha = 0), and shift and orientation.",
               &O::searches);
  objects::add_completion_keys(s, "mesh.", &O::completion);
  using M = MeshOptions;
  s.add("mesh.poisson_depths", {1, 10}, "Octree depths of the Poisson meshes.", &O::mesh,
        &M::poisson_depths);
  s.add_choice("mesh.plausibility", {"without", "with"},
               "Poisson without, and with the plausibility as per-point confidence.", &O::mesh,
               &M::plausibility);
  s.add("mesh.poisson_samples_per_node", {1.0, 50.0},
        "Poisson: minimum samples per octree node (PCL's default 1).", &O::mesh,
        &M::poisson_samples_per_node);
  using D = shape::DelaunayParams;
  s.add("delaunay.samples", {3, 1000000}, "Original points sampled for the baseline.", &O::delaunay,
        &D::samples);
  s.add_enum(
      "delaunay.back",
      {{"contour_cap", shape::DelaunayBack::kContourCap}, {"table", shape::DelaunayBack::kTable}},
      "Baseline's back side: the contour triangulated again through its points (the "
      "thesis), or the seen surface extruded down to the table (a stronger prior).",
      &O::delaunay, &D::back);
  s.add("delaunay.edge_factor", {0.1, 100.0},
        "Baseline: triangles with an edge over this times the median edge are dropped.",
        &O::delaunay, &D::edge_factor);
  using E = EvalOptions;
  s.add("eval.samples", {100, 10000000}, "Uniform samples of the true surface per mesh (MeshDev).",
        &O::eval, &E::samples);
  s.add("eval.example_object", {0, 100000}, "Index in `objects` of the example figure.", &O::eval,
        &E::example_object);
  s.add("eval.example_orientation", {0, 100000},
        "Index in `orientations_deg` of the example figure.", &O::eval, &E::example_orientation);
  s.add("output.write_meshes",
        "Write every reconstructed mesh as meshes/<object>/<orientation>_<search>_<method>.ply "
        "(binary PLY, table frame, metres; open in MeshLab).",
        &O::write_meshes);
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  if (o.objects.empty()) p.fail("objects", "the list is empty");
  if (o.orientations_deg.empty()) p.fail("orientations_deg", "the list is empty");
  const auto n_objects = static_cast<std::int64_t>(o.objects.size());
  const auto n_orientations = static_cast<std::int64_t>(o.orientations_deg.size());
  check_index(p, "eval.example_object", o.eval.example_object, n_objects, "an index of objects",
              std::to_string(n_objects) + " listed");
  check_index(p, "eval.example_orientation", o.eval.example_orientation, n_orientations,
              "an index of orientations_deg", std::to_string(n_orientations) + " listed");
}

}  // namespace tabletop::studies::shape_completion
