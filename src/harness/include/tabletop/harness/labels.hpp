#pragma once
// What a person reads in place of a machine name: report headings, table captions and headers,
// figure axes and legends. Each study keeps one label table (Aggregation::labels) for its table
// names, column names and key values; a name it does not list reads by the general rule below.
// CSVs keep the machine names.
#include <map>
#include <string>

namespace tabletop::harness {

using Labels = std::map<std::string, std::string>;

/// The general reading of a machine name: a unit suffix becomes a unit in brackets
/// (yaw_deg -> "yaw [deg]"), known abbreviations are capitalised (smse_all -> "SMSE all"), and the
/// underscores become spaces.
std::string generic_label(const std::string& name);

/// `labels`' entry for `name`, else generic_label(name).
std::string label(const Labels& labels, const std::string& name);

/// A table's or figure's heading: `labels`' entry for "table:<name>" when there is one (a table
/// named like a column or a key value, "auc", takes its long title from there and leaves "auc"
/// its short label), else label(labels, name).
std::string heading(const Labels& labels, const std::string& name);

}  // namespace tabletop::harness
