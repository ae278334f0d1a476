#pragma once
// What the studies' option tests share: a config text resolved against a study's schema, and the
// message of its cross-key check.
#include <string>

#include "tabletop/core/error.hpp"
#include "tabletop/core/options.hpp"

namespace tabletop::testing {

/// `yaml` resolved against the schema as if read from the file test.yaml.
template <class O>
Params resolve_options(const OptionSchema<O>& schema, const std::string& yaml) {
  return resolve_params_text(schema.params(), yaml, "test.yaml", {});
}

/// The ConfigError `check` raises for `yaml`, or "no error".
template <class O, class Check>
std::string check_message(const OptionSchema<O>& schema, Check check, const std::string& yaml) {
  const Params p = resolve_options(schema, yaml);
  try {
    check(schema.parse(p), p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace tabletop::testing
