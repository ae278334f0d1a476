#include "shape_context/labels.hpp"

namespace tabletop::studies::shape_context {

const harness::Labels& labels() {
  static const harness::Labels kTable = {
      {"table:auc", "AUC per training set and model"},
      {"auc", "AUC"},
      {"best_balanced_accuracy", "best balanced accuracy"},
      {"majority_accuracy", "majority share"},
      {"balanced_accuracy", "Balanced accuracy per training set and model"},
      {"best_accuracy", "Best accuracy per training set and model"},
      {"repeatability", "Repeatability of the predicted points"},
      {"robustness", "Robustness to segmentation errors"},
      {"roc_pencils", "ROC, trained on pencils"},
      {"roc_mugs_cups", "ROC, trained on mugs and cups"},
      {"roc_pencils_erasers_martini", "ROC, trained on pencils, erasers and a martini glass"},
      {"roc_pencils_mugs", "ROC, trained on pencils and mugs"},
      {"maps_pencils", "Grasp maps, trained on pencils"},
      {"maps_mugs_cups", "Grasp maps, trained on mugs and cups"},
      {"maps_pencils_erasers_martini",
       "Grasp maps, trained on pencils, erasers and a martini glass"},
      {"maps_pencils_mugs", "Grasp maps, trained on pencils and mugs"},
      {"training_set", "training set"},
      {"pencils", "pencils"},
      {"mugs_cups", "mugs and cups"},
      {"pencils_erasers_martini", "pencils, erasers and martini glass"},
      {"pencils_mugs", "pencils and mugs"},
      {"SCOrigSVM", "SC + original features, SVM"},
      {"SCSVM", "shape context, SVM"},
      {"OrigSVM", "original features, SVM"},
      {"OrigLog", "original features, logistic"},
      {"model", "model"},
      {"level", "segmentation error"},
      {"box", "bounding box"},
      {"dilated", "dilated"},
      {"ragged", "ragged"},
      {"h_trained", "h (trained objects)"},
      {"h_untrained", "h (new objects)"},
      {"h_per_point", "h per point"},
      {"deviation", "deviation (share of the image diagonal)"}};
  return kTable;
}

}  // namespace tabletop::studies::shape_context
