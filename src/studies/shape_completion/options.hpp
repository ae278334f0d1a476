#pragma once
// The options of study 5 (shape-completion): every configuration key is a field here, declared
// once in options.cpp with its doc and range; its default is the field's initial value.
#include <cstdint>
#include <string>
#include <vector>

#include "objects/object_views.hpp"
#include "objects/real_views.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/shape/surface.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::shape_completion {

struct MeshOptions {
  std::vector<std::int64_t> poisson_depths{5, 7};
  std::vector<std::string> plausibility{"without", "with"};  // as Poisson confidence
  double poisson_samples_per_node = 1.0;                     // PCL's default
};

struct EvalOptions {
  int samples = 20000;  // uniform samples of the true surface per mesh (MeshDev)
  // The example figure's view, by name: an object of `objects` (synthetic) or a model of the
  // recorded frames; empty: the first. Synthetic: one of orientations_deg (unset: the first);
  // recorded: a frame id (empty: the first frame showing the object).
  std::string example_object;
  double example_orientation_deg = 0;
  std::string example_frame;
};

enum class Source { kSynthetic, kRecorded };

/// The searches `symmetry.searches` accepts: shift only, shift and orientation, and both kept to
/// planes through the seen footprint.
const std::vector<std::string>& search_names();
/// Whether a search keeps to the footprint (its name ends in _footprint).
bool search_within_footprint(const std::string& search);

struct Options {
  Source source = Source::kSynthetic;
  objects::RealViewOptions recorded;
  std::vector<std::string> objects = objects::catalogue();  // names or mesh paths
  std::vector<double> orientations_deg{0, 45, 90, 135, 180, 225, 270, 315};
  synth::ObjectViewParams view;
  std::vector<std::string> searches{"shift", "shift_orientation"};
  shape::CompletionParams completion = objects::default_completion();
  MeshOptions mesh;
  shape::DelaunayParams delaunay;
  EvalOptions eval;
  bool write_meshes = false;
};

const OptionSchema<Options>& options();
/// Cross-key checks (Params::fail naming the key).
void check(const Options& o, const Params& p);

}  // namespace tabletop::studies::shape_completion
