#pragma once
// Training cells for GP occupancy prediction (thesis ch. 4.1): drawn from the observed cells
// with probability proportional to their confidence |p(occ) - 0.5|, occupied and free drawn
// separately because occupied space is much smaller than free space.
#include <cstddef>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop::maps {

struct TrainingSelection {
  std::vector<std::size_t> occupied, free;  // indices into the candidate arrays, in draw order
};

/// Weighted sampling without replacement (Efraimidis & Spirakis 2006: the k largest keys
/// u^(1/w)). Candidates with weight 0 are never drawn; when fewer candidates than requested
/// exist, all are taken. `weighted` false draws uniformly.
std::vector<std::size_t> sample_without_replacement(const std::vector<double>& weights,
                                                    std::size_t count, Rng& rng,
                                                    bool weighted = true);

/// `probability` holds p(occ) of each candidate (observed) cell: label occupied when > 0.5.
TrainingSelection select_training_cells(const std::vector<double>& probability,
                                        std::size_t max_occupied, std::size_t num_free, Rng& rng,
                                        bool confidence_weighted = true);

}  // namespace tabletop::maps
