#pragma once
// Trials of a plan that is not thread-safe (it calls a library with process-wide state, such as
// PCL's Poisson reconstruction with its static allocators) run in worker processes forked from
// the harness. Workers take trial indices from a counter in shared memory, write each output to
// a scratch directory (as the checkpoint's exact JSON) and to the run's trial store; the harness
// reads them back. A worker that dies (a crash in a library) costs only the trial it was
// running, which is recorded as an error naming the signal; the other trials go on. Workers send
// their stdout to /dev/null (libraries that print there cannot corrupt the harness's output).
// Internal to the harness.
#include <cstddef>
#include <functional>
#include <vector>

#include "tabletop/core/progress.hpp"
#include "tabletop/harness/runner.hpp"

namespace tabletop::harness::detail {

/// Runs the trials `todo` of `plan` on `jobs` worker processes into outputs[i]. `run_one` runs
/// one trial (catching its exceptions). Must be called while the process has one thread.
/// `limits`: each worker's address space may grow by limits.memory_mb beyond what it holds at
/// the start (RLIMIT_AS); a trial running longer than limits.timeout_s is killed with its worker
/// and recorded as status "timeout".
void run_in_worker_processes(const std::vector<std::size_t>& todo, int jobs,
                             const std::function<TrialOutput(std::size_t)>& run_one,
                             std::vector<TrialOutput>& outputs, const TrialStore* store,
                             Progress& progress, const TrialLimits& limits = {});

}  // namespace tabletop::harness::detail
