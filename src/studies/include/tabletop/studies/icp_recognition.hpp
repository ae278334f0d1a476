#pragma once
// Study 6 (thesis sec. 7.2.4): registering known object models by ICP to the original partial
// cloud, to the symmetry-completed cloud, and (weighted ICP) to the completed cloud weighted by
// plausibility; pose errors, recognition by the lowest registration error, convergence basin.
#include <memory>

#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

std::unique_ptr<Study> make_icp_recognition_study();

}  // namespace tabletop::studies
