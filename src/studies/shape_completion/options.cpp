#include "shape_completion/options.hpp"

namespace tabletop::studies::shape_completion {
namespace {

using O = Options;

void declare(OptionSchema<O>& s) {
  s.add_enum("source", {{"synthetic", Source::kSynthetic}, {"recorded", Source::kRecorded}},
             "Views: synthetic stereo views of `objects` (the thesis's protocol), or the recorded "
             "YCB-Video frames (every labelled object a real RGB-D view, scored against "
             "YCB-Video's model points at the annotated pose).",
             &O::source);
  s.when("source", "synthetic", [&] {
    objects::add_objects_key(s, &O::objects);
    s.add("orientations_deg", {-360, 360},
          "Turns of each object about the vertical; 0 puts its longest footprint axis parallel "
          "to the image plane.",
          &O::orientations_deg);
    objects::add_view_keys(s, &O::view);
  });
  s.when("source", "recorded", [&] {
    objects::add_real_view_keys(s, &O::recorded);
    s.add("eval.example_frame",
          "Frame id of the example figure's view (e.g. 000001); empty: the first frame that shows "
          "eval.example_object.",
          &O::eval, &EvalOptions::example_frame);
  });
  s.add_choice("symmetry.searches", search_names(),
               "Searches compared: the shift only (alpha = 0), shift and orientation, and the "
               "same two kept to planes that cut the seen footprint (_footprint; the others "
               "follow symmetry.within_footprint).",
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
  s.when("source", "synthetic", [&] {
    s.add("eval.samples", {100, 10000000},
          "Uniform samples of the true surface per mesh (MeshDev; recorded views use YCB-Video's "
          "model points).",
          &O::eval, &E::samples);
    s.add("eval.example_orientation_deg", {-360, 360},
          "Orientation of the example figure's view, one of orientations_deg (unset: the first).",
          &O::eval, &E::example_orientation_deg);
  });
  s.add("eval.example_object",
        "Object of the example figure's view, by name: one of objects (synthetic) or a model of "
        "the recorded frames; empty: the first.",
        &O::eval, &E::example_object);
  s.add("output.write_meshes",
        "Write every reconstructed mesh as meshes/<object>/<orientation>_<search>_<method>.ply "
        "(binary PLY, table frame, metres; open in MeshLab).",
        &O::write_meshes);
}

}  // namespace

const std::vector<std::string>& search_names() {
  static const std::vector<std::string> kNames{"shift", "shift_orientation", "shift_footprint",
                                               "shift_orientation_footprint"};
  return kNames;
}

bool search_within_footprint(const std::string& search) {
  const std::string suffix = "_footprint";
  return search.size() > suffix.size() &&
         search.compare(search.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  if (o.searches.empty()) p.fail("symmetry.searches", "the list is empty");
  objects::check_completion_keys(o.completion, p);
  if (o.source == Source::kRecorded) return;  // the example's names: checked against the views
  if (o.objects.empty()) p.fail("objects", "the list is empty");
  if (o.orientations_deg.empty()) p.fail("orientations_deg", "the list is empty");
}

}  // namespace tabletop::studies::shape_completion
