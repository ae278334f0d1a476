#include "example/study.hpp"

#include "example/aggregate.hpp"
#include "example/labels.hpp"
#include "example/options.hpp"
#include "example/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::example {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "example",
       .title = "Template study: unseen heights of a 1-D table-top profile (not from the thesis)",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       // What `compare --summary` and `summarize` put side by side: the error on the hidden
       // cells, per method (the pairs are the same scene and camera height).
       .headline =
           [](const Options&) {
             return harness::HeadlineMetric{"rmse_hidden_m", {"method"}, false};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::example
