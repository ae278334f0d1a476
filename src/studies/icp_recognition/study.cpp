#include "icp_recognition/study.hpp"

#include "icp_recognition/aggregate.hpp"
#include "icp_recognition/labels.hpp"
#include "icp_recognition/options.hpp"
#include "icp_recognition/plan.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::icp_recognition {

std::unique_ptr<harness::Study> make_study() {
  return harness::make_study<Options>(
      {.name = "icp-recognition",
       .title = "ICP and weighted ICP of known models to partial and completed clouds: pose and "
                "recognition",
       .options = &options,
       .check = &check,
       .plan = &make_plan,
       .aggregate = &aggregate,
       .headline =
           [](const Options&) {
             return harness::HeadlineMetric{"pose_ok", {"target", "init", "model"}, true};
           },
       .labels = &labels});
}

}  // namespace tabletop::studies::icp_recognition
