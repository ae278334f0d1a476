#pragma once
// Every study of tabletop, registered with the harness, and what every run records of the
// libraries behind them.
#include "tabletop/harness/registry.hpp"

namespace tabletop::studies {

/// The registry of the `tabletop` command: the studies in the order `tabletop list` shows them.
const harness::Registry& registry();

}  // namespace tabletop::studies
