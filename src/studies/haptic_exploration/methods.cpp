#include "haptic_exploration/methods.hpp"

#include "haptic_exploration/options.hpp"

namespace tabletop::studies::haptic_exploration {

const harness::MethodTable<Strategy>& strategies() {
  using explore::Utility;
  static const harness::MethodTable<Strategy> kTable{{"stc", {true, Utility::kVariance}},
                                                     {"prm_u1", {false, Utility::kVariance}},
                                                     {"prm_u2", {false, Utility::kTradeOff}},
                                                     {"prm_u3", {false, Utility::kDiscounted}}};
  return kTable;
}

const std::vector<std::string>& strategy_names() { return strategies().names(); }

}  // namespace tabletop::studies::haptic_exploration
