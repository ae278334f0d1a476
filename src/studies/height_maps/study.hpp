#pragma once
// Study 3 (thesis ch. 4.2): height maps of a table top from stereo, fused per cell and predicted
// by GP regression against interpolation baselines.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::height_maps {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::height_maps
