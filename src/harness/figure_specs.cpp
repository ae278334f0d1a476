#include "tabletop/harness/figure_specs.hpp"

#include <nlohmann/json.hpp>

namespace tabletop::harness {

std::string curves_figure(const CurvesFigure& f) {
  nlohmann::ordered_json j{
      {"kind", "curves"},   {"table", f.table},   {"x", f.x},
      {"y", "mean"},        {"low", "ci95_low"},  {"high", "ci95_high"},
      {"series", f.series}, {"facet", f.facet},   {"filter", {{"metric", f.metric}}},
      {"title", f.title},   {"xlabel", f.xlabel}, {"ylabel", f.ylabel}};
  for (const auto& [column, values] : f.filter) j["filter"][column] = values;
  return j.dump();
}

}  // namespace tabletop::harness
