#include "haptic_exploration/methods.hpp"

#include "haptic_exploration/options.hpp"

namespace tabletop::studies::haptic_exploration {

const harness::MethodTable<Strategy>& strategies() {
  using explore::Utility;
  static const harness::MethodTable<Strategy> table{{"stc", {true, Utility::kVariance}},
                                                    {"prm_u1", {false, Utility::kVariance}},
                                                    {"prm_u2", {false, Utility::kTradeOff}},
                                                    {"prm_u3", {false, Utility::kDiscounted}}};
  return table;
}

const std::vector<std::string>& strategy_names() {
  static const std::vector<std::string> names = strategies().names();
  return names;
}

}  // namespace tabletop::studies::haptic_exploration
