#pragma once
// What the studies' unit tests share: a table of an aggregation by name.
#include <stdexcept>
#include <string>

#include "tabletop/harness/study.hpp"

namespace tabletop::testing {

inline const Table& table_named(const harness::Aggregation& agg, const std::string& name) {
  for (const auto& t : agg.tables)
    if (t.name == name) return t.table;
  throw std::logic_error("no table " + name);
}

}  // namespace tabletop::testing
