#pragma once
// What study 7 compares, registered once: the thesis's four training sets (name -> classes) and
// its four models (name -> which descriptors, which classifier).
#include <string>
#include <vector>

#include "tabletop/harness/method_table.hpp"

namespace tabletop::studies::shape_context {

struct TrainingSet {
  std::vector<std::string> classes;  // synth::grasp_class names
};
const harness::MethodTable<TrainingSet>& training_sets();

struct Model {
  bool shape_context;  // the patch's shape-context histograms
  bool filter_bank;    // the patch's filter-bank responses
  bool svm;            // RBF SVM with Platt probabilities (else logistic regression)
};
const harness::MethodTable<Model>& models();

}  // namespace tabletop::studies::shape_context
