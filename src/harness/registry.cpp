#include "tabletop/harness/registry.hpp"

#include <stdexcept>

#include "tabletop/core/error.hpp"
#include "tabletop/core/params.hpp"

namespace tabletop::harness {

Registry& Registry::add(std::unique_ptr<Study> study) {
  for (const auto& s : studies_)
    if (s->name() == study->name())
      throw std::logic_error("study registered twice: " + study->name());
  studies_.push_back(std::move(study));
  return *this;
}

Registry& Registry::on_run(std::function<void(Manifest&)> prepare) {
  prepare_.push_back(std::move(prepare));
  return *this;
}

const Study& Registry::find(const std::string& name, const std::string& where) const {
  std::string known;
  std::vector<std::string> names;
  for (const auto& s : studies_) {
    if (s->name() == name) return *s;
    known += (known.empty() ? "" : ", ") + s->name();
    names.push_back(s->name());
  }
  throw ConfigError(where + ": study: '" + name + "' is not one of " + known +
                    did_you_mean(name, names));
}

void Registry::prepare_run(Manifest& manifest) const {
  for (const auto& p : prepare_) p(manifest);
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

}  // namespace tabletop::harness
