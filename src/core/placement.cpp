#include "tabletop/core/placement.hpp"

namespace tabletop {

const char* placement_name(Placement placement) {
  switch (placement) {
    case Placement::kNextTo:
      return "next_to";
    case Placement::kInFrontOf:
      return "in_front_of";
    case Placement::kOnTopOf:
      return "on_top_of";
  }
  return "?";
}

std::optional<Placement> placement_from_name(const std::string& name) {
  for (Placement p : {Placement::kNextTo, Placement::kInFrontOf, Placement::kOnTopOf}) {
    if (name == placement_name(p)) return p;
  }
  return std::nullopt;
}

}  // namespace tabletop
