#include "tabletop/core/trial_grid.hpp"

#include <algorithm>

namespace tabletop {

TrialGrid& TrialGrid::add(std::string name, std::vector<Cell> values) {
  std::vector<std::vector<Cell>> rows;
  rows.reserve(values.size());
  for (auto& v : values) rows.push_back({std::move(v)});
  return add_compound({std::move(name)}, std::move(rows));
}

TrialGrid& TrialGrid::add(std::string name, const std::vector<std::string>& values) {
  return add(std::move(name), std::vector<Cell>(values.begin(), values.end()));
}

TrialGrid& TrialGrid::add(std::string name, const std::vector<std::int64_t>& values) {
  return add(std::move(name), std::vector<Cell>(values.begin(), values.end()));
}

TrialGrid& TrialGrid::add(std::string name, const std::vector<double>& values) {
  std::vector<Cell> cells;
  for (double v : values) cells.push_back(number_cell(v));
  return add(std::move(name), std::move(cells));
}

TrialGrid& TrialGrid::add_count(std::string name, std::size_t n) {
  std::vector<Cell> cells;
  for (std::size_t k = 0; k < n; ++k) cells.emplace_back(static_cast<std::int64_t>(k));
  return add(std::move(name), std::move(cells));
}

TrialGrid& TrialGrid::add_compound(std::vector<std::string> names,
                                   std::vector<std::vector<Cell>> values) {
  for (const auto& row : values)
    if (row.size() != names.size())
      throw std::logic_error("TrialGrid: a key row of factor '" + names.front() + "' has " +
                             std::to_string(row.size()) + " cells for " +
                             std::to_string(names.size()) + " columns");
  for (const auto& n : names)
    for (const auto& f : factors_)
      if (std::find(f.names.begin(), f.names.end(), n) != f.names.end())
        throw std::logic_error("TrialGrid: column '" + n + "' added twice");
  factors_.push_back({std::move(names), std::move(values)});
  return *this;
}

TrialGrid& TrialGrid::columns_in_order(std::vector<std::string> names) {
  std::vector<std::string> all;
  for (const auto& f : factors_) all.insert(all.end(), f.names.begin(), f.names.end());
  if (!std::is_permutation(names.begin(), names.end(), all.begin(), all.end()))
    throw std::logic_error("TrialGrid::columns_in_order: not a permutation of the factors");
  order_ = std::move(names);
  return *this;
}

std::size_t TrialGrid::size() const {
  if (factors_.empty()) return 0;
  std::size_t n = 1;
  for (const auto& f : factors_) n *= f.values.size();
  return n;
}

std::size_t TrialGrid::factor(const std::string& name) const {
  for (std::size_t k = 0; k < factors_.size(); ++k)
    if (std::find(factors_[k].names.begin(), factors_[k].names.end(), name) !=
        factors_[k].names.end())
      return k;
  throw std::logic_error("TrialGrid: no factor '" + name + "'");
}

std::vector<std::string> TrialGrid::columns() const {
  if (!order_.empty()) return order_;
  std::vector<std::string> out;
  for (const auto& f : factors_) out.insert(out.end(), f.names.begin(), f.names.end());
  return out;
}

std::vector<std::size_t> TrialGrid::positions(std::size_t trial) const {
  if (trial >= size())
    throw std::logic_error("TrialGrid: trial " + std::to_string(trial) + " of " +
                           std::to_string(size()));
  std::vector<std::size_t> p(factors_.size());
  for (std::size_t k = factors_.size(); k-- > 0;) {
    p[k] = trial % factors_[k].values.size();
    trial /= factors_[k].values.size();
  }
  return p;
}

std::size_t TrialGrid::position(std::size_t trial, std::size_t f) const {
  return positions(trial).at(f);
}

std::size_t TrialGrid::trial(const std::vector<std::size_t>& positions) const {
  if (positions.size() != factors_.size())
    throw std::logic_error("TrialGrid::trial: wrong number of positions");
  std::size_t i = 0;
  for (std::size_t k = 0; k < factors_.size(); ++k) {
    if (positions[k] >= factors_[k].values.size())
      throw std::logic_error("TrialGrid::trial: position out of range");
    i = i * factors_[k].values.size() + positions[k];
  }
  return i;
}

std::vector<Cell> TrialGrid::key(std::size_t trial) const {
  const auto p = positions(trial);
  std::vector<std::string> names;
  std::vector<Cell> cells;
  for (std::size_t k = 0; k < factors_.size(); ++k) {
    names.insert(names.end(), factors_[k].names.begin(), factors_[k].names.end());
    const auto& row = factors_[k].values[p[k]];
    cells.insert(cells.end(), row.begin(), row.end());
  }
  if (order_.empty()) return cells;
  std::vector<Cell> out;
  for (const auto& n : order_)
    out.push_back(
        cells[static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin())]);
  return out;
}

}  // namespace tabletop
