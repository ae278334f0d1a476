#pragma once
// Height maps over exploration time (thesis ch. 4.2; the part of study 3 that needs study 2's
// planner): a synthetic table top's fused map (stereo, with or without recognition) is explored
// by haptic height measurements. The finger moves one cell per step along the roadmap's path to
// the goal with the best discounted utility U3 (explore::plan_roadmap) and measures the height
// of every cell it reaches (noise R3), fused by the cell's Kalman filter. The planner's variance
// is a measured cell's fused variance, and elsewhere the confidence-subset GP's predictive
// variance, conditioned on every haptic measurement (explore::VarianceField).
// Every `exploration.every` measurements each method predicts the whole map again.
#include <memory>

#include "height_maps/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::height_maps {

/// The trials of mode: exploration (scene x resolution x recognition; one row per method).
std::unique_ptr<harness::StudyPlan> make_exploration_plan(const Options& o,
                                                          const harness::RunEnv& env);

}  // namespace tabletop::studies::height_maps
