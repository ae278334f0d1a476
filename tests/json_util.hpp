#pragma once
// Reading the reference fixtures of tests/data/ (made by tests/reference/*.py).
#include <Eigen/Core>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace tabletop::testing {

inline nlohmann::json load_fixture(const std::string& name) {
  std::ifstream in(std::string(TABLETOP_TEST_DATA_DIR) + "/" + name);
  if (!in.good()) throw std::runtime_error("missing fixture tests/data/" + name);
  return nlohmann::json::parse(in);
}

inline Eigen::MatrixXd matrix_of(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

inline Eigen::VectorXd vector_of(const nlohmann::json& v) {
  Eigen::VectorXd out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out(i) = v[i].get<double>();
  return out;
}

}  // namespace tabletop::testing
