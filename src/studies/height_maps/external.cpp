#include "height_maps/external.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "tabletop/core/error.hpp"
#include "tabletop/harness/external_files.hpp"

namespace tabletop::studies::height_maps {

harness::UnitFiles map_files(const FusedMap& m) {
  std::vector<std::size_t> all(m.known.size());
  for (std::size_t c = 0; c < all.size(); ++c) all[c] = c;
  const Eigen::MatrixXd x_all = cell_centres(m, all);
  std::vector<double> w, v, x, y, known, height, variance;
  for (std::size_t c = 0; c < all.size(); ++c) {
    const auto ci = static_cast<Eigen::Index>(c);
    w.push_back(static_cast<double>(c % m.cols)), v.push_back(static_cast<double>(c / m.cols));
    x.push_back(x_all(ci, 0)), y.push_back(x_all(ci, 1));
    known.push_back(m.known[c]);
    height.push_back(m.known[c] ? m.mean[c] : NAN);
    variance.push_back(m.known[c] ? m.variance[c] : NAN);
  }
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.17g", m.cell_m);
  return {
      {"grid.json", "{\"cols\": " + std::to_string(m.cols) +
                        ", \"rows\": " + std::to_string(m.rows) + ", \"cell_m\": " + cell + "}\n"},
      {"map.csv", harness::csv_columns({"w", "v", "x_m", "y_m", "known", "height_m", "variance_m2"},
                                       {w, v, x, y, known, height, variance})}};
}

std::vector<std::vector<double>> read_prediction(const std::filesystem::path& dir, std::size_t n) {
  return harness::read_prediction_table(dir / "prediction.csv",
                                        {{"height_m"},
                                         {"variance_m2", std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::infinity(), true}},
                                        n);
}

harness::UnitFiles prediction_files(const std::vector<double>& mean,
                                    const std::vector<double>& variance) {
  if (variance.empty()) return {{"prediction.csv", harness::csv_columns({"height_m"}, {mean})}};
  return {{"prediction.csv", harness::csv_columns({"height_m", "variance_m2"}, {mean, variance})}};
}

harness::UnitFiles every_cell_prediction_files(const MethodOutcome& mo, std::size_t n,
                                               const std::string& method, const std::string& unit) {
  std::size_t finite = 0;
  for (double v : mo.prediction.mean) finite += std::isfinite(v);
  if (mo.prediction.mean.size() != n || finite != n)
    throw DataError("--predictions-of " + method + ": it does not predict every cell of " + unit +
                    " (" + mo.status + "); an outside method must");
  return prediction_files(mo.prediction.mean, mo.noisy_variance.size() == n
                                                  ? mo.noisy_variance
                                                  : std::vector<double>{});
}

MethodOutcome outside_outcome(const std::filesystem::path& dir, std::size_t n) {
  std::vector<std::vector<double>> p = read_prediction(dir, n);
  MethodOutcome mo;
  mo.status = "ok";
  mo.prediction.mean = std::move(p[0]);
  mo.noisy_variance = std::move(p[1]);
  mo.seconds = NAN;  // the outside method's time is its own
  return mo;
}

}  // namespace tabletop::studies::height_maps
