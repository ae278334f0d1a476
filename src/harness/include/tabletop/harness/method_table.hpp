#pragma once
// The methods a study compares, registered once: name -> object with one call (after OMPL's
// planner registry). The names are the choices of the study's method key and the `method`
// column of its trials; the synthetic and recorded paths both look methods up here, so adding a
// method touches one place.
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tabletop::harness {

template <class Method>
class MethodTable {
 public:
  MethodTable(std::initializer_list<std::pair<std::string, Method>> methods) : methods_(methods) {
    for (const auto& [n, m] : methods_) names_.push_back(n);
  }

  /// The method of that name; std::logic_error when there is none (the schema's choices come
  /// from names(), so a config cannot name a missing one).
  const Method& at(const std::string& name) const {
    for (const auto& [n, m] : methods_)
      if (n == name) return m;
    throw std::logic_error("no method '" + name + "'");
  }
  /// The names, in registration order.
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::pair<std::string, Method>> methods_;
  std::vector<std::string> names_;
};

}  // namespace tabletop::harness
