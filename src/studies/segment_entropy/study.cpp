#include "segment_entropy/study.hpp"

#include "segment_entropy/aggregate.hpp"
#include "segment_entropy/labels.hpp"
#include "segment_entropy/options.hpp"
#include "segment_entropy/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::segment_entropy {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "segment-entropy",
       .title = "Study 4: spotting merged object hypotheses by their entropy, and repairing them "
                "through a dialog (thesis ch. 5)",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options&) {
             return harness::HeadlineMetric{"labelled_right", {"source", "method"}, true};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::segment_entropy
