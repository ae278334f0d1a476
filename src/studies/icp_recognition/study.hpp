#pragma once
// Study 6 (thesis sec. 7.2.4): ICP and weighted ICP of known models to partial and completed
// clouds, for pose estimation and recognition.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::icp_recognition {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::icp_recognition
