#pragma once
// Study 2 (thesis ch. 4.1.2-4.1.6): exploring the unseen part of a table top with a tactile
// finger, by spanning-tree coverage or an active-learning roadmap.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::haptic_exploration {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::haptic_exploration
