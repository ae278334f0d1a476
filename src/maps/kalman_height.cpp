#include "tabletop/maps/kalman_height.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabletop::maps {
namespace {

template <typename T>
[[noreturn]] void bad(const char* fn, const std::string& field, const std::string& rule,
                      const T& value) {
  std::ostringstream s;
  s.precision(17);
  s << fn << ": " << field << " " << rule << ", got " << value;
  throw std::invalid_argument(s.str());
}

}  // namespace

HeightFusion::HeightFusion(int cols, int rows) : cols_(cols), rows_(rows) {
  if (cols < 1) bad("HeightFusion::HeightFusion", "cols", "must be >= 1", cols);
  if (rows < 1) bad("HeightFusion::HeightFusion", "rows", "must be >= 1", rows);
  const std::size_t cells = static_cast<std::size_t>(cols) * rows;
  mean_.assign(cells, 0.0);
  variance_.assign(cells, 0.0);
  known_.assign(cells, 0);
}

void HeightFusion::check_cell(const char* fn, std::size_t cell) const {
  if (cell >= known_.size()) {
    bad(fn, "cell", "must be < size() = " + std::to_string(known_.size()), cell);
  }
}

void HeightFusion::check_known(const char* fn, std::size_t cell) const {
  check_cell(fn, cell);
  if (!known_[cell]) {
    throw std::logic_error(std::string(fn) + ": cell " + std::to_string(cell) +
                           " is unknown (never measured)");
  }
}

void HeightFusion::update(std::size_t cell, double z_m, double variance_m2) {
  constexpr const char* kFn = "HeightFusion::update";
  check_cell(kFn, cell);
  if (!std::isfinite(z_m))
    bad(kFn, "z_m", "must be finite (cell " + std::to_string(cell) + ")", z_m);
  if (!(std::isfinite(variance_m2) && variance_m2 > 0.0)) {
    bad(kFn, "variance_m2", "must be finite and > 0 (cell " + std::to_string(cell) + ")",
        variance_m2);
  }
  if (!known_[cell]) {
    mean_[cell] = z_m;
    variance_[cell] = variance_m2;
    known_[cell] = 1;
    return;
  }
  const double p = variance_[cell];
  const double gain = p / (p + variance_m2);
  mean_[cell] += gain * (z_m - mean_[cell]);
  variance_[cell] = gain * variance_m2;  // (1 - K) P = P R / (P + R) = K R
}

bool HeightFusion::known(std::size_t cell) const {
  check_cell("HeightFusion::known", cell);
  return known_[cell] != 0;
}

double HeightFusion::mean(std::size_t cell) const {
  check_known("HeightFusion::mean", cell);
  return mean_[cell];
}

double HeightFusion::variance(std::size_t cell) const {
  check_known("HeightFusion::variance", cell);
  return variance_[cell];
}

}  // namespace tabletop::maps
