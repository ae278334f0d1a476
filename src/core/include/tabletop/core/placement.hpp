#pragma once
// How two objects on a table stand relative to each other, as a person tells a robot (thesis
// ch. 5.3): the vocabulary shared by the coloured-scene generator (synth) and the segmentation
// dialog (segment). Seen from the robot's camera: next to = side by side across the view, in
// front of = one nearer the camera, on top of = stacked.
#include <optional>
#include <string>

namespace tabletop {

enum class Placement { kNextTo, kInFrontOf, kOnTopOf };

/// next_to, in_front_of, on_top_of.
const char* placement_name(Placement placement);
/// The placement of a name above; nullopt for any other text.
std::optional<Placement> placement_from_name(const std::string& name);

}  // namespace tabletop
