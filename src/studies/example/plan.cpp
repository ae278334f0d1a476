// A trial of the template study: a random 1-D table-top profile (boxes on a 1 m line), the
// cells a camera 0.5 m to the left at the trial's height sees over the boxes (with noise), and
// every method's prediction of every cell, scored on the cells it did not see.
#include "example/plan.hpp"

#include <algorithm>
#include <cmath>

#include "example/methods.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::example {
namespace {

// The height of every cell centre: the table (0) or the tallest box over it.
std::vector<double> random_profile(const ProfileOptions& p, Rng& rng) {
  std::vector<double> h(static_cast<std::size_t>(p.cells), 0.0);
  for (int b = 0; b < p.boxes; ++b) {
    const double centre = rng.uniform(0.1, 0.9), half = rng.uniform(0.02, 0.1);
    const double height = rng.uniform(0.02, p.max_height_m);
    for (std::size_t c = 0; c < h.size(); ++c) {
      const double x = (static_cast<double>(c) + 0.5) / static_cast<double>(h.size());
      if (std::abs(x - centre) <= half) h[c] = std::max(h[c], height);
    }
  }
  return h;
}

// Whether the top of each cell is in sight of a camera at (-0.5 m, z): no nearer cell's top
// rises above the line of sight.
std::vector<bool> seen_from(const std::vector<double>& h, double z) {
  const double n = static_cast<double>(h.size());
  std::vector<bool> seen(h.size(), true);
  for (std::size_t c = 0; c < h.size(); ++c) {
    const double xc = (static_cast<double>(c) + 0.5) / n;
    for (std::size_t j = 0; j < c && seen[c]; ++j) {
      const double xj = (static_cast<double>(j) + 0.5) / n;
      seen[c] = h[j] <= z + (h[c] - z) * (xj + 0.5) / (xc + 0.5) + 1e-12;
    }
  }
  return seen;
}

double rmse(const std::vector<double>& truth, const std::vector<double>& pred,
            const std::vector<bool>& use) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t c = 0; c < truth.size(); ++c)
    if (use[c]) sum += (pred[c] - truth[c]) * (pred[c] - truth[c]), ++n;
  return n ? std::sqrt(sum / static_cast<double>(n)) : NAN;
}

class ExamplePlan final : public harness::GridPlan {
 public:
  ExamplePlan(const Options& o, const harness::RunEnv& env)
      : GridPlan(TrialGrid()
                     .add_count("scene", static_cast<std::size_t>(o.scenes))
                     .add("camera_height_m", o.camera_heights_m),
                 {.inner_keys = {"method"},
                  .results = {"n_cells", "n_seen", "rmse_hidden_m", "rmse_all_m"},
                  .timings = {"method", "predict_s"}}),
        o_(o),
        seed_(env.seed) {}

  harness::TrialOutput run_trial(std::size_t i) const override {
    const auto [scene, camera] = grid().split<2>(i);
    // The profile depends on the scene only: every camera height sees the same one (paired).
    Rng profile_rng = Rng::derive(seed_, "example/profile", scene);
    const std::vector<double> truth = random_profile(o_.profile, profile_rng);
    const std::vector<bool> seen = seen_from(truth, o_.camera_heights_m[camera]);
    Rng noise_rng = Rng::derive(seed_, "example/noise", scene, camera);
    std::vector<double> xs, ys;
    Eigen::VectorXd query(static_cast<Eigen::Index>(truth.size()));
    for (std::size_t c = 0; c < truth.size(); ++c) {
      query(static_cast<Eigen::Index>(c)) = (static_cast<double>(c) + 0.5) / truth.size();
      if (seen[c])
        xs.push_back(query(static_cast<Eigen::Index>(c))),
            ys.push_back(truth[c] + noise_rng.normal(0, o_.noise_m));
    }
    const Eigen::VectorXd x = Eigen::Map<Eigen::VectorXd>(xs.data(), xs.size());
    const Eigen::VectorXd y = Eigen::Map<Eigen::VectorXd>(ys.data(), ys.size());
    std::vector<bool> hidden(seen.size()), all(seen.size(), true);
    for (std::size_t c = 0; c < seen.size(); ++c) hidden[c] = !seen[c];
    harness::TrialOutput out;
    for (const auto& name : o_.methods) {
      const auto t0 = harness::Clock::now();
      const std::vector<double> pred = methods().at(name)(x, y, query);
      Row r = row();
      r["method"] = name;
      r["n_cells"] = static_cast<std::int64_t>(truth.size());
      r["n_seen"] = static_cast<std::int64_t>(xs.size());
      r["rmse_hidden_m"] = number_cell(rmse(truth, pred, hidden));
      r["rmse_all_m"] = number_cell(rmse(truth, pred, all));
      out.rows.push_back(r.cells());
      Row t = timing_row();
      t["method"] = name;
      t["predict_s"] = harness::seconds_since(t0);
      out.timing_rows.push_back(t.cells());
    }
    return out;
  }

 private:
  Options o_;
  std::uint64_t seed_;
};

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  return std::make_unique<ExamplePlan>(o, env);
}

}  // namespace tabletop::studies::example
