#include "shape_completion/study.hpp"

#include "shape_completion/aggregate.hpp"
#include "shape_completion/labels.hpp"
#include "shape_completion/options.hpp"
#include "shape_completion/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::shape_completion {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "shape-completion",
       .title = "Symmetry-based completion of unknown objects, Poisson meshing, mesh deviation",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options&) {
             return harness::HeadlineMetric{"dev_median_m", {"search", "method"}, false};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::shape_completion
