#include "shape_context/study.hpp"

#include "shape_context/aggregate.hpp"
#include "shape_context/labels.hpp"
#include "shape_context/options.hpp"
#include "shape_context/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::shape_context {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "shape-context",
       .title = "Grasping points from global shape (shape context) against local appearance",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options&) {
             return harness::HeadlineMetric{"auc", {"model"}, true};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::shape_context
