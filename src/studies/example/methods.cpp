#include "example/methods.hpp"

#include <algorithm>

#include "example/options.hpp"
#include "tabletop/gp/regression.hpp"

namespace tabletop::studies::example {
namespace {

// The seen height nearest to each query.
std::vector<double> nearest(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& q) {
  std::vector<double> out;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    Eigen::Index best = 0;
    (x.array() - q(k)).abs().minCoeff(&best);
    out.push_back(y(best));
  }
  return out;
}

// Linear between the neighbouring seen heights, constant beyond the ends.
std::vector<double> linear(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& q) {
  std::vector<double> out;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const auto* hi = std::lower_bound(x.data(), x.data() + x.size(), q(k));
    if (hi == x.data()) {
      out.push_back(y(0));
    } else if (hi == x.data() + x.size()) {
      out.push_back(y(x.size() - 1));
    } else {
      const Eigen::Index b = hi - x.data(), a = b - 1;
      const double t = (q(k) - x(a)) / (x(b) - x(a));
      out.push_back((1 - t) * y(a) + t * y(b));
    }
  }
  return out;
}

// The GP mean of an SE kernel, hyperparameters learned by maximising the marginal likelihood.
std::vector<double> gp_se(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                          const Eigen::VectorXd& q) {
  gp::KernelInit init;
  init.length_scale = 0.05;  // [m]
  init.signal_std = 0.1;     // [m]
  gp::GpRegressor g(gp::make_kernel("SE", 1, init), 0.01);
  gp::HyperFitOptions fit;
  fit.max_iterations = 30;
  g.fit(x, y, fit);
  const Eigen::VectorXd mean = g.predict(q).mean;
  return {mean.data(), mean.data() + mean.size()};
}

}  // namespace

const harness::MethodTable<Predict>& methods() {
  static const harness::MethodTable<Predict> kTable{
      {"nearest", &nearest}, {"linear", &linear}, {"gp", &gp_se}};
  return kTable;
}

const std::vector<std::string>& method_names() { return methods().names(); }

}  // namespace tabletop::studies::example
