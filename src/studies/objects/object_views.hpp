#pragma once
// What the shape-completion and ICP-recognition studies share (internal): the object catalogue
// (procedural household shapes, the YCB scans, mesh files), the partial-view keys and the
// symmetry completion's keys, and the conversions from parameters to their structs.
#include <string>
#include <vector>

#include "tabletop/core/mesh.hpp"
#include "tabletop/core/params.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/harness/study.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::detail {

struct Object {
  std::string name;    // the trials' object column
  std::string source;  // procedural | ycb | file
  TriangleMesh mesh;   // object frame as given
};

/// A condition under which keys apply (ParamSchema::only_if); empty key: always.
struct AppliesWhen {
  std::string key, value;
};

/// The `objects` key: procedural names, YCB scan names and mesh paths (no default).
void add_objects_key(ParamSchema& s, const AppliesWhen& when = {});
/// The objects listed in `objects`, loaded and checked (DataError naming the entry for a bad
/// mesh or a missing data root; a config error for an unknown name or a duplicate).
std::vector<Object> load_objects(const Params& p, const harness::RunEnv& env);

/// view.*: the partial stereo view of one object (study 5's camera and noise).
void add_view_keys(ParamSchema& s, const AppliesWhen& when = {});
synth::ObjectViewParams view_params(const Params& p);

/// symmetry.*: the symmetry search; and the completion's outlier and normal keys under
/// `prefix` (shape-completion: "mesh.", icp-recognition: "completion.").
void add_completion_keys(ParamSchema& s, const std::string& prefix);
shape::CompletionParams completion_params(const Params& p, const std::string& prefix);

/// The view as the symmetry search sees it: intrinsics, camera, depth and mask.
shape::ViewGeometry view_geometry(const synth::ObjectView& view);

}  // namespace tabletop::studies::detail
