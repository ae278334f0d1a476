#pragma once
// Study 3 (thesis ch. 4.2): height maps of a table top from stereo, fused per cell and predicted
// by GP regression against interpolation baselines.
#include <memory>

#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

std::unique_ptr<Study> make_height_maps_study();

}  // namespace tabletop::studies
