#pragma once
// The trials of study 6: every view (an object in an orientation, or a labelled object of a
// YCB-Video frame) is completed by the symmetry search, and every model is registered to every
// target from every initial pose (and the true model from the sweep); one row per registration.
#include <memory>
#include <string>

#include "icp_recognition/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::icp_recognition {

/// The label of an initial-pose condition: "gt" for the true pose, else the signed yaw offset.
std::string condition_label(double yaw_deg);

/// The plan of a run; loads the objects and samples the models, or reads the YCB-Video frames
/// and models, first.
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::icp_recognition
