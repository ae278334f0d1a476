#include "tabletop/harness/labels.hpp"

#include <array>
#include <utility>
#include <vector>

namespace tabletop::harness {

std::string generic_label(const std::string& name) {
  static const std::array<std::pair<const char*, const char*>, 8> kUnits = {{{"_deg", " [deg]"},
                                                                             {"_mm2", " [mm²]"},
                                                                             {"_mm", " [mm]"},
                                                                             {"_m2", " [m²]"},
                                                                             {"_m", " [m]"},
                                                                             {"_px", " [px]"},
                                                                             {"_s", " [s]"},
                                                                             {"_pct", " [%]"}}};
  static const std::map<std::string, std::string> kWords = {{"auc", "AUC"},
                                                            {"smse", "SMSE"},
                                                            {"msll", "MSLL"},
                                                            {"gp", "GP"},
                                                            {"sc", "SC"},
                                                            {"adds", "ADD-S"},
                                                            {"add", "ADD"},
                                                            {"ci95", "95% CI"},
                                                            {"mse", "MSE"},
                                                            {"roc", "ROC"},
                                                            {"icp", "ICP"},
                                                            {"svm", "SVM"},
                                                            {"init", "initial pose"},
                                                            {"gt", "ground truth"},
                                                            {"fpr", "false positive rate"},
                                                            {"tpr", "true positive rate"},
                                                            {"std", "std"},
                                                            {"pct", "%"}};
  std::string text = name, unit;
  for (const auto& [suffix, shown] : kUnits) {
    const std::string s = suffix;
    if (text.size() > s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0) {
      text.resize(text.size() - s.size());
      unit = shown;
      break;
    }
  }
  std::string out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('_', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!word.empty()) {
      const auto it = kWords.find(word);
      out += (out.empty() ? "" : " ") + (it == kWords.end() ? word : it->second);
    }
    start = end + 1;
  }
  return out.empty() ? name : out + unit;
}

std::string label(const Labels& labels, const std::string& name) {
  const auto it = labels.find(name);
  return it == labels.end() ? generic_label(name) : it->second;
}

std::string heading(const Labels& labels, const std::string& name) {
  const auto it = labels.find("table:" + name);
  return it == labels.end() ? label(labels, name) : it->second;
}

}  // namespace tabletop::harness
