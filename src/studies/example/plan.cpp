// A trial of the template study: a random 1-D table-top profile (boxes on a 1 m line), the
// cells a camera 0.5 m to the left at the trial's height sees over the boxes (with noise), and
// every method's prediction of every cell, scored on the cells it did not see.
#include "example/plan.hpp"

#include <algorithm>
#include <cmath>

#include "example/methods.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/external_files.hpp"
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

// What the methods of one trial see (x, y: the seen cells) and are scored against.
struct Inputs {
  std::vector<double> truth;
  std::vector<bool> seen;
  Eigen::VectorXd x, y, query;
};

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
        seed_(env.seed),
        external_(env.external) {
    harness::refuse_builtin_name(external_, methods().names(),
                                 "a built-in method of the example study");
  }

  harness::TrialOutput run_trial(std::size_t i) const override {
    const Inputs in = inputs(i);
    std::vector<bool> hidden(in.seen.size()), all(in.seen.size(), true);
    for (std::size_t c = 0; c < in.seen.size(); ++c) hidden[c] = !in.seen[c];
    harness::TrialOutput out;
    auto score = [&](const std::string& name, const std::vector<double>& pred, double seconds) {
      Row r = row();
      r["method"] = name;
      r["n_cells"] = static_cast<std::int64_t>(in.truth.size());
      r["n_seen"] = static_cast<std::int64_t>(in.x.size());
      r["rmse_hidden_m"] = number_cell(rmse(in.truth, pred, hidden));
      r["rmse_all_m"] = number_cell(rmse(in.truth, pred, all));
      out.rows.push_back(r.cells());
      Row t = timing_row();
      t["method"] = name;
      t["predict_s"] = number_cell(seconds);
      out.timing_rows.push_back(t.cells());
    };
    for (const auto& name : o_.methods) {
      const auto t0 = harness::Clock::now();
      const std::vector<double> pred = methods().at(name)(in.x, in.y, in.query);
      score(name, pred, harness::seconds_since(t0));
    }
    if (external_)  // the outside method's time is its own: not measured here
      score(external_->name,
            read_prediction(external_->predictions / trial_unit(i), in.truth.size()), NAN);
    return out;
  }

  // ---- outside methods: a unit is a trial (every method sees the same seen cells)
  std::vector<harness::ExportUnit> export_units() const override { return trial_units(); }
  harness::UnitFiles export_files(std::size_t i) const override {
    const Inputs in = inputs(i);
    const std::vector<double> x(in.x.data(), in.x.data() + in.x.size()),
        y(in.y.data(), in.y.data() + in.y.size()),
        q(in.query.data(), in.query.data() + in.query.size());
    return {{"observed.csv", harness::csv_columns({"x_m", "height_m"}, {x, y})},
            {"query.csv", harness::csv_columns({"x_m"}, {q})}};
  }
  harness::UnitFiles method_predictions(std::size_t i, const std::string& method) const override {
    harness::require_method(method, methods().names(), "a method of the example study");
    const Inputs in = inputs(i);
    return {{"prediction.csv",
             harness::csv_columns({"height_m"}, {methods().at(method)(in.x, in.y, in.query)})}};
  }
  std::vector<std::string> check_predictions(std::size_t /* every trial queries every cell */,
                                             const std::filesystem::path& dir) const override {
    (void)read_prediction(dir, static_cast<std::size_t>(o_.profile.cells));
    return {"prediction.csv"};
  }

 private:
  Inputs inputs(std::size_t i) const {
    const auto [scene, camera] = grid().split<2>(i);
    Inputs in;
    // The profile depends on the scene only: every camera height sees the same one (paired).
    Rng profile_rng = Rng::derive(seed_, "example/profile", scene);
    in.truth = random_profile(o_.profile, profile_rng);
    in.seen = seen_from(in.truth, o_.camera_heights_m[camera]);
    Rng noise_rng = Rng::derive(seed_, "example/noise", scene, camera);
    std::vector<double> xs, ys;
    in.query.resize(static_cast<Eigen::Index>(in.truth.size()));
    for (std::size_t c = 0; c < in.truth.size(); ++c) {
      in.query(static_cast<Eigen::Index>(c)) =
          (static_cast<double>(c) + 0.5) / static_cast<double>(in.truth.size());
      if (in.seen[c])
        xs.push_back(in.query(static_cast<Eigen::Index>(c))),
            ys.push_back(in.truth[c] + noise_rng.normal(0, o_.noise_m));
    }
    in.x = Eigen::Map<Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
    in.y = Eigen::Map<Eigen::VectorXd>(ys.data(), static_cast<Eigen::Index>(ys.size()));
    return in;
  }
  // prediction.csv: the height of every query cell, in query.csv's order.
  static std::vector<double> read_prediction(const std::filesystem::path& dir, std::size_t cells) {
    return harness::read_prediction_column(dir / "prediction.csv", "height_m", cells);
  }

  Options o_;
  std::uint64_t seed_;
  std::optional<harness::ExternalMethod> external_;
};

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  return std::make_unique<ExamplePlan>(o, env);
}

}  // namespace tabletop::studies::example
