#pragma once
// Transitional: the harness's study types under their old namespace, while the studies move to
// src/studies/<study>/ one by one. Removed when the last study has moved.
#include "tabletop/harness/study.hpp"

namespace tabletop::studies {
using harness::Aggregation;
using harness::ReportFigure;
using harness::ReportTable;
using harness::RunEnv;
using harness::Study;
using harness::StudyPlan;
using harness::TrialOutput;
using harness::TrialTables;
}  // namespace tabletop::studies
