#include "shape_context/methods.hpp"

#include "shape_context/options.hpp"

namespace tabletop::studies::shape_context {

const harness::MethodTable<TrainingSet>& training_sets() {
  static const harness::MethodTable<TrainingSet> kTable{
      {"pencils", {{"pencil"}}},
      {"mugs_cups", {{"mug", "cup"}}},
      {"pencils_erasers_martini", {{"pencil", "eraser", "martini_glass"}}},
      {"pencils_mugs", {{"pencil", "mug"}}}};
  return kTable;
}

const harness::MethodTable<Model>& models() {
  static const harness::MethodTable<Model> kTable{{"SCOrigSVM", {true, true, true}},
                                                  {"SCSVM", {true, false, true}},
                                                  {"OrigSVM", {false, true, true}},
                                                  {"OrigLog", {false, true, false}}};
  return kTable;
}

const std::vector<std::string>& training_set_names() { return training_sets().names(); }

const std::vector<std::string>& model_names() { return models().names(); }

}  // namespace tabletop::studies::shape_context
