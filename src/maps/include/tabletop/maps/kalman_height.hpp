#pragma once
// Fusion of height measurements per cell (thesis eq. 4.26, 4.34): each cell of the height map is a
// scalar Kalman filter with a static process model, h_t = h_{t-1} and no process noise, so the
// prediction step leaves mean and variance unchanged and only measurement updates act. A cell
// starts unknown (infinite prior variance); the first measurement sets it to (z, R), the limit of
// the update as the prior variance goes to infinity. Cell index = v * cols + w, w along table x.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tabletop::maps {

class HeightFusion {
 public:
  /// Throws std::invalid_argument if cols or rows < 1.
  HeightFusion(int cols, int rows);

  /// Fuses the measurement z_m with variance variance_m2 into `cell`. Unknown cell: mean = z_m,
  /// variance = variance_m2. Known cell: K = P / (P + R), x += K (z - x), P = (1 - K) P (evaluated
  /// as K R, the same value without the cancellation in 1 - K when P >> R). Throws
  /// std::invalid_argument, leaving the filter unchanged, for cell >= size(), a non-finite z_m, or
  /// a variance_m2 that is not finite and > 0 (so NaN is never written over a fused value).
  void update(std::size_t cell, double z_m, double variance_m2);

  /// True once the cell has had a measurement. Throws std::invalid_argument for cell >= size().
  bool known(std::size_t cell) const;
  /// Posterior mean [m]. Throws std::logic_error for an unknown cell, std::invalid_argument for
  /// cell >= size().
  double mean(std::size_t cell) const;
  /// Posterior variance [m^2]. Throws like mean().
  double variance(std::size_t cell) const;

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  std::size_t size() const { return known_.size(); }
  /// 1 for known cells, 0 for unknown ones; index = v * cols + w.
  std::vector<std::uint8_t> known_mask() const { return known_; }

 private:
  void check_cell(const char* fn, std::size_t cell) const;
  void check_known(const char* fn, std::size_t cell) const;

  int cols_ = 0;
  int rows_ = 0;
  std::vector<double> mean_;      // [m]; meaningless where unknown
  std::vector<double> variance_;  // [m^2]; meaningless where unknown
  std::vector<std::uint8_t> known_;
};

}  // namespace tabletop::maps
