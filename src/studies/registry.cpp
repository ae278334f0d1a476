#include <algorithm>

#include "tabletop/core/error.hpp"
#include "tabletop/studies/height_maps.hpp"
#include "tabletop/studies/icp_recognition.hpp"
#include "tabletop/studies/occupancy_kernels.hpp"
#include "tabletop/studies/shape_completion.hpp"
#include "tabletop/studies/shape_context.hpp"
#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

const std::vector<std::unique_ptr<Study>>& registry() {
  static const std::vector<std::unique_ptr<Study>> studies = [] {
    std::vector<std::unique_ptr<Study>> s;
    s.push_back(make_occupancy_kernels_study());
    s.push_back(make_height_maps_study());
    s.push_back(make_shape_completion_study());
    s.push_back(make_icp_recognition_study());
    s.push_back(make_shape_context_study());
    return s;
  }();
  return studies;
}

const Study& find_study(const std::string& name, const std::string& where) {
  std::string known;
  for (const auto& s : registry()) {
    if (s->name() == name) return *s;
    known += (known.empty() ? "" : ", ") + s->name();
  }
  throw ConfigError(where + ": study: '" + name + "' is not one of " + known);
}

ParamSchema config_schema(const Study& study) {
  ParamSchema schema;
  schema.add_choice("study", study.name(), {study.name()}, "The study this config runs.");
  schema.add_int("seed", 1, 0, 9.0e15,
                 "Master seed; every trial's generator derives from (seed, study, trial).");
  const ParamSchema own = study.schema();
  for (const auto& spec : own.specs()) schema.append(spec);
  return schema;
}

}  // namespace tabletop::studies
