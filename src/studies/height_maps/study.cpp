#include "height_maps/study.hpp"

#include "height_maps/aggregate.hpp"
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
       .aggregate = &aggregate});
}

}  // namespace tabletop::studies::height_maps
