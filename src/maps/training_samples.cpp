#include "tabletop/maps/training_samples.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tabletop::maps {

std::vector<std::size_t> sample_without_replacement(const std::vector<double>& weights,
                                                    std::size_t count, Rng& rng, bool weighted) {
  // Keys in log form: log(u) / w, larger is better; ties broken by index for determinism.
  std::vector<std::pair<double, std::size_t>> keys;
  keys.reserve(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double u = rng.uniform();
    if (!(weights[i] > 0)) continue;
    const double w = weighted ? weights[i] : 1.0;
    keys.emplace_back(std::log(std::max(u, 1e-300)) / w, i);
  }
  count = std::min(count, keys.size());
  std::partial_sort(keys.begin(), keys.begin() + count, keys.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first > b.first : a.second < b.second;
                    });
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count; ++k) out.push_back(keys[k].second);
  return out;
}

TrainingSelection select_training_cells(const std::vector<double>& probability,
                                        std::size_t max_occupied, std::size_t num_free, Rng& rng,
                                        bool confidence_weighted) {
  std::vector<double> w_occ(probability.size(), 0.0), w_free(probability.size(), 0.0);
  for (std::size_t i = 0; i < probability.size(); ++i) {
    const double c = std::fabs(probability[i] - 0.5);
    (probability[i] > 0.5 ? w_occ : w_free)[i] = c;
  }
  TrainingSelection s;
  s.occupied = sample_without_replacement(w_occ, max_occupied, rng, confidence_weighted);
  s.free = sample_without_replacement(w_free, num_free, rng, confidence_weighted);
  return s;
}

}  // namespace tabletop::maps
