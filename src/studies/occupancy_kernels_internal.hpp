#pragma once
// Shared between the trial code and the aggregation of the occupancy-kernels study.
#include <string>
#include <vector>

#include "tabletop/core/params.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/studies/study.hpp"

namespace tabletop::studies::occupancy {

inline const char* kStudyName = "occupancy-kernels";

ParamSchema schema();
void validate(const Params& p);
std::unique_ptr<StudyPlan> make_plan(const Params& p, const RunEnv& env);
Aggregation aggregate(const Params& p, const TrialTables& t);

/// The (kernel, free samples) of the example figure: the configured ones when run, else the
/// first of each list.
std::string example_kernel(const Params& p);
std::int64_t example_free_samples(const Params& p);

/// The log-hyperparameter columns of trials.csv (the union over all kernels).
const std::vector<std::string>& hyperparameter_columns();

}  // namespace tabletop::studies::occupancy
