#pragma once
// The trials of a study as the cartesian product of its factors (scenes x settings x methods):
// trial index <-> the position of each factor, and the key cells of trials.csv. Every study's
// plan is one of these, so no study decodes a trial index by hand.
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabletop/core/table.hpp"

namespace tabletop {

class TrialGrid {
 public:
  /// Adds a factor. The first factor added varies slowest, the last fastest: trial i of a grid
  /// of factors (a, b, c) is a = i / (|b| |c|), b = (i / |c|) % |b|, c = i % |c|. Each value is
  /// the factor's key cell in trials.csv.
  TrialGrid& add(std::string name, std::vector<Cell> values);
  TrialGrid& add(std::string name, const std::vector<std::string>& values);
  TrialGrid& add(std::string name, const std::vector<std::int64_t>& values);
  TrialGrid& add(std::string name, const std::vector<double>& values);
  /// A factor of `n` positions keyed 0, 1, ..., n - 1 (scenes).
  TrialGrid& add_count(std::string name, std::size_t n);
  /// A factor whose positions are keyed by several columns (a recorded view: object and frame);
  /// every row of `values` has one cell per name.
  TrialGrid& add_compound(std::vector<std::string> names, std::vector<std::vector<Cell>> values);
  /// The key columns of trials.csv in this order (a permutation of the factors' columns);
  /// default: the order the factors were added.
  TrialGrid& columns_in_order(std::vector<std::string> names);

  std::size_t size() const;
  std::size_t factors() const { return factors_.size(); }
  /// Positions of factor `f` (in the order added).
  std::size_t extent(std::size_t f) const { return factors_.at(f).values.size(); }
  /// Index of the factor with column `name` (std::logic_error when there is none).
  std::size_t factor(const std::string& name) const;

  /// The key columns and trial i's key cells, in the key-column order.
  std::vector<std::string> columns() const;
  std::vector<Cell> key(std::size_t trial) const;

  /// The position of every factor (in the order added) in trial `trial`.
  std::vector<std::size_t> positions(std::size_t trial) const;
  /// The same as an array, for structured bindings: `auto [scene, n_free, kernel] = split<3>(i)`.
  template <std::size_t N>
  std::array<std::size_t, N> split(std::size_t trial) const {
    if (N != factors_.size())
      throw std::logic_error("TrialGrid::split: " + std::to_string(N) + " names for " +
                             std::to_string(factors_.size()) + " factors");
    const auto p = positions(trial);
    std::array<std::size_t, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = p[k];
    return out;
  }
  /// The position of factor `f` in trial `trial`.
  std::size_t position(std::size_t trial, std::size_t f) const;
  /// The trial at these positions (inverse of `positions`).
  std::size_t trial(const std::vector<std::size_t>& positions) const;

 private:
  struct Factor {
    std::vector<std::string> names;
    std::vector<std::vector<Cell>> values;  // one row of key cells per position
  };
  std::vector<Factor> factors_;
  std::vector<std::string> order_;  // key-column order; empty: as added
};

}  // namespace tabletop
