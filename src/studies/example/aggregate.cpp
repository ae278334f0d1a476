#include "example/aggregate.hpp"

#include <nlohmann/json.hpp>

#include "tabletop/core/table_ops.hpp"

namespace tabletop::studies::example {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  harness::Aggregation agg;
  agg.headline = "summary";
  // A table: group, summarise (mean, std, 95% interval, median across scenes).
  agg.tables.push_back(
      {"summary",
       "RMSE of each method's heights against the truth on the cells the camera "
       "did not see and on every cell [m], per camera height, across scenes",
       summarise_long(tt.trials, {"camera_height_m", "method"}, {"rmse_hidden_m", "rmse_all_m"})});
  // Wall times go to timing/ (deterministic = false): compare leaves them out.
  agg.tables.push_back(
      {"timing", "Wall time per prediction [s]",
       summarise(tt.timings, {"method"},
                 {stat("n", "predict_s", Stat::kN), stat("median_s", "predict_s", Stat::kMedian)},
                 Where::all()),
       false});
  // A figure: a specification scripts/plot.py draws from a table (never from recomputed data).
  const nlohmann::ordered_json box{
      {"kind", "box"},       {"table", "trials.csv"},    {"value", "rmse_hidden_m"},
      {"group", "method"},   {"hue", "camera_height_m"}, {"title", "Heights of the unseen cells"},
      {"ylabel", "RMSE [m]"}};
  agg.figures.push_back({"rmse_hidden",
                         "Per-scene RMSE on the unseen cells per method, boxes per camera height.",
                         box.dump()});
  agg.notes_markdown = "The template study (src/studies/example/): " + std::to_string(o.scenes) +
                       " random 1-D profiles seen by a camera beside them; not a thesis study.";
  return agg;
}

}  // namespace tabletop::studies::example
