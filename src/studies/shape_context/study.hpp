#pragma once
// Study 7 (thesis sec. 7.4): grasping points from global shape (shape context) against local
// appearance (the filter bank).
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::shape_context {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::shape_context
