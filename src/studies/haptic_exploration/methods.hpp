#pragma once
// The exploration strategies study 2 compares, registered once: spanning-tree coverage, and the
// probabilistic roadmap with each utility.
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/harness/method_table.hpp"

namespace tabletop::studies::haptic_exploration {

struct Strategy {
  bool coverage;             // spanning-tree coverage (else the roadmap)
  explore::Utility utility;  // the roadmap's utility
};

const harness::MethodTable<Strategy>& strategies();

}  // namespace tabletop::studies::haptic_exploration
