#include "occupancy_kernels/study.hpp"

#include "occupancy_kernels/aggregate.hpp"
#include "occupancy_kernels/labels.hpp"
#include "occupancy_kernels/options.hpp"
#include "occupancy_kernels/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::occupancy_kernels {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "occupancy-kernels",
       .title = "Covariance functions for GP occupancy-grid prediction (thesis ch. 4.1)",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options& o) {
             // Recorded clouds have no truth behind their occluders: the shadow hold-outs'
             // AUC, as the recorded tables lead with.
             return harness::HeadlineMetric{
                 o.source == Source::kRecorded ? "auc_shadow" : "auc_unobserved",
                 {"kernel", "n_free"},
                 true};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::occupancy_kernels
