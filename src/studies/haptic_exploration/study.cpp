#include "haptic_exploration/study.hpp"

#include "haptic_exploration/aggregate.hpp"
#include "haptic_exploration/labels.hpp"
#include "haptic_exploration/options.hpp"
#include "haptic_exploration/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::haptic_exploration {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "haptic-exploration",
       .title = "Exploring the unseen table top by touch: spanning-tree coverage against an "
                "active-learning roadmap (thesis ch. 4.1.2-4.1.6)",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options&) {
             return harness::HeadlineMetric{
                 "auc_area_unknown", {"strategy", "model", "kernel"}, true};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::haptic_exploration
