#pragma once
// Segment entropy: the label table (harness/labels.hpp) of its report headings, table and figure
// names, column names and key values. CSVs keep the machine names.
#include "tabletop/harness/labels.hpp"

namespace tabletop::studies::segment_entropy {

const harness::Labels& labels();

}  // namespace tabletop::studies::segment_entropy
