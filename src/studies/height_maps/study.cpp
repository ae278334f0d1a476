#include "height_maps/study.hpp"

#include "height_maps/aggregate.hpp"
#include "height_maps/labels.hpp"
#include "height_maps/options.hpp"
#include "height_maps/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::height_maps {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "height-maps",
       .title = "Table-top height maps from stereo, predicted by GP regression (thesis ch. 4.2)",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options& o) {
             if (o.source == Source::kRecorded)
               return harness::HeadlineMetric{"smse_shadow", {"method"}, false};
             if (o.mode == Mode::kExploration)
               return harness::HeadlineMetric{
                   "smse_unseen_final", {"method", "resolution", "recognition"}, false};
             return harness::HeadlineMetric{
                 "smse_pred_truth_all", {"method", "resolution", "recognition"}, false};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::height_maps
