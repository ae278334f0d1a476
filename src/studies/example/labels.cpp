#include "example/labels.hpp"

namespace tabletop::studies::example {

const harness::Labels& labels() {
  static const harness::Labels kTable = {
      {"summary", "Height error per method"},      {"rmse_hidden", "Error on the hidden heights"},
      {"camera_height_m", "camera height [m]"},    {"rmse_all_m", "RMSE, all cells [m]"},
      {"rmse_hidden_m", "RMSE, hidden cells [m]"}, {"gp", "GP regression"},
      {"linear", "linear interpolation"},          {"nearest", "nearest neighbour"}};
  return kTable;
}

}  // namespace tabletop::studies::example
