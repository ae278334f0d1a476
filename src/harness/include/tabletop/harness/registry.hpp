#pragma once
// The studies a `tabletop` binary runs, by name, and what every run records of the libraries
// behind them (after OMPL's planner registry): the harness knows studies only through this.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tabletop/core/params.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness {

class Registry {
 public:
  /// Adds a study; a second study of the same name is a logic error.
  Registry& add(std::unique_ptr<Study> study);
  /// Called once per run before its trials: records library versions and notes in the manifest
  /// and sets up the process (e.g. one BLAS thread per trial). Several run in order.
  Registry& on_run(std::function<void(Manifest&)> prepare);

  const std::vector<std::unique_ptr<Study>>& studies() const { return studies_; }
  /// The study of that name; a ConfigError "`where`: study: 'x' is not one of ..." otherwise.
  const Study& find(const std::string& name, const std::string& where) const;
  void prepare_run(Manifest& manifest) const;

 private:
  std::vector<std::unique_ptr<Study>> studies_;
  std::vector<std::function<void(Manifest&)>> prepare_;
};

/// The full schema of a study's configs: `study`, `seed`, then the study's own keys.
ParamSchema config_schema(const Study& study);

}  // namespace tabletop::harness
