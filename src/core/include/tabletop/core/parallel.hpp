#pragma once
// Parallel map over independent work items. Each item writes only its own output slot, so the
// result does not depend on the number of jobs or the scheduling.
#include <cstddef>
#include <functional>

namespace tabletop {

class Progress;

/// Calls fn(i) for i in [0, n) on `jobs` threads (jobs <= 1: the calling thread). Items are
/// handed out in index order. The first exception thrown by fn is rethrown after all threads
/// stop (items not yet started are skipped). `progress` (optional) is advanced once per item.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn,
                  Progress* progress = nullptr);

}  // namespace tabletop
