#pragma once
// The files of height-maps' outside methods (`tabletop export` / `score`,
// docs/external-methods.md#height-maps): what a method may see of a fused map, and its
// prediction of every cell, shared by the synthetic, recorded and exploration plans.
#include <filesystem>
#include <string>
#include <vector>

#include "height_maps/fused_map.hpp"
#include "height_maps/methods.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::height_maps {

/// grid.json and map.csv of `m`: every cell's centre, whether it is known, and its fused height
/// and variance (nan where unknown).
harness::UnitFiles map_files(const FusedMap& m);

/// prediction.csv in `dir`: height_m of every one of `n` cells (map.csv's order), and optionally
/// variance_m2 (> 0), the predictive variance of a new measurement; DataError naming the file.
std::vector<std::vector<double>> read_prediction(const std::filesystem::path& dir, std::size_t n);

/// A built-in method's prediction.csv: its mean, and its predictive variance when not empty.
harness::UnitFiles prediction_files(const std::vector<double>& mean,
                                    const std::vector<double>& variance);

/// A built-in method's prediction.csv of every one of `n` cells of `unit`, as `export
/// --predictions-of` writes it; DataError unless it predicts every cell (an outside method must).
harness::UnitFiles every_cell_prediction_files(const MethodOutcome& mo, std::size_t n,
                                               const std::string& method, const std::string& unit);

/// The outside method's prediction in `dir` as a method's outcome (its time is its own: NaN).
MethodOutcome outside_outcome(const std::filesystem::path& dir, std::size_t n);

}  // namespace tabletop::studies::height_maps
