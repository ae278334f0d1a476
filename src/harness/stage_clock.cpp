#include "tabletop/harness/stage_clock.hpp"

#include "tabletop/core/table_ops.hpp"

namespace tabletop::harness {

Table stage_timing_table(const Table& timings) {
  return summarise(
      timings, {"stage"},
      {stat("n", "seconds", Stat::kN), stat("mean_s", "seconds", Stat::kMean),
       stat("median_s", "seconds", Stat::kMedian), stat("max_s", "seconds", Stat::kMax)},
      Where::all(), {.order = GroupOrder::kFirstAppearance});
}

}  // namespace tabletop::harness
