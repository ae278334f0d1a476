#pragma once
// Study 4 (segment-entropy): spotting merged object hypotheses by their entropy, and repairing
// them through a dialog.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::segment_entropy {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::segment_entropy
