#include "tabletop/learn/svm.hpp"

#include <libsvm/svm.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace tabletop::learn {
namespace {

void quiet(const char*) {}

// The prediction's packed support vectors: panels of kPanelVectors vectors of kLanes doubles.
constexpr int kLanes = 4, kPanelVectors = 8;
constexpr Eigen::Index kPanel = Eigen::Index{kLanes} * kPanelVectors;

// A libsvm problem over the rows of x: dense nodes (index 1..d, then -1), kept alive with it.
struct Problem {
  std::vector<std::vector<svm_node>> rows;
  std::vector<svm_node*> pointers;
  std::vector<double> y;
  svm_problem prob{};
};

std::vector<svm_node> nodes(const Eigen::VectorXd& x) {
  std::vector<svm_node> v(static_cast<std::size_t>(x.size()) + 1);
  for (Eigen::Index j = 0; j < x.size(); ++j)
    v[static_cast<std::size_t>(j)] = {static_cast<int>(j) + 1, x(j)};
  v.back() = {-1, 0.0};
  return v;
}

// Points libsvm's problem at the rows and labels (once they are all in place).
void link_problem(Problem& p) {
  for (auto& r : p.rows) p.pointers.push_back(r.data());
  p.prob.l = static_cast<int>(p.rows.size());
  p.prob.y = p.y.data();
  p.prob.x = p.pointers.data();
}

std::unique_ptr<Problem> make_problem(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                                      const char* who) {
  if (x.rows() == 0) throw std::invalid_argument(std::string(who) + ": no samples");
  if (static_cast<std::size_t>(x.rows()) != labels.size())
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(labels.size()) +
                                " labels for " + std::to_string(x.rows()) + " samples");
  if (!x.allFinite()) throw std::invalid_argument(std::string(who) + ": non-finite feature");
  bool zero = false, one = false;
  auto p = std::make_unique<Problem>();
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const int l = labels[static_cast<std::size_t>(i)];
    if (l != 0 && l != 1)
      throw std::invalid_argument(std::string(who) + ": label " + std::to_string(i) + " = " +
                                  std::to_string(l) + " (must be 0 or 1)");
    zero |= l == 0, one |= l == 1;
    p->rows.push_back(nodes(x.row(i).transpose()));
    p->y.push_back(l);
  }
  if (!zero || !one)
    throw std::invalid_argument(std::string(who) + ": needs samples of both classes");
  link_problem(*p);
  return p;
}

// The exponent's distances of libsvm's RBF training kernel, x_i'x_i + x_j'x_j - 2 x_i'x_j with
// each dot product summed in node order as libsvm's Kernel::dot sums it, so that
// exp(-gamma * d_ij) is bit for bit the kernel value libsvm's solver would compute.
Eigen::MatrixXd libsvm_rbf_distances(const Problem& p) {
  const auto n = static_cast<Eigen::Index>(p.rows.size());
  auto dot = [](const svm_node* a, const svm_node* b) {
    double sum = 0;
    while (a->index != -1 && b->index != -1) {
      if (a->index == b->index) {
        sum += a->value * b->value;
        ++a, ++b;
      } else if (a->index > b->index) {
        ++b;
      } else {
        ++a;
      }
    }
    return sum;
  };
  Eigen::VectorXd square(n);
  for (Eigen::Index i = 0; i < n; ++i)
    square(i) =
        dot(p.pointers[static_cast<std::size_t>(i)], p.pointers[static_cast<std::size_t>(i)]);
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i)
      d(i, j) = d(j, i) =
          square(i) + square(j) -
          2 * dot(p.pointers[static_cast<std::size_t>(i)], p.pointers[static_cast<std::size_t>(j)]);
  return d;
}

// The same samples with libsvm's precomputed kernel: row i is (0: serial number i + 1), then
// exp(-gamma d_ij) for every j.
std::unique_ptr<Problem> precomputed_problem(const Problem& p, const Eigen::MatrixXd& d,
                                             double gamma) {
  auto q = std::make_unique<Problem>();
  const auto n = static_cast<Eigen::Index>(p.rows.size());
  q->rows.resize(p.rows.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    auto& row = q->rows[static_cast<std::size_t>(i)];
    row.resize(static_cast<std::size_t>(n) + 2);
    row[0] = {0, static_cast<double>(i + 1)};
    for (Eigen::Index j = 0; j < n; ++j)
      row[static_cast<std::size_t>(j) + 1] = {static_cast<int>(j) + 1, std::exp(-gamma * d(i, j))};
    row.back() = {-1, 0.0};
  }
  q->y = p.y;
  link_problem(*q);
  return q;
}

svm_parameter make_param(double c, double gamma, bool probability, double eps, double cache_mb) {
  svm_parameter s{};
  s.svm_type = C_SVC;
  s.kernel_type = RBF;
  s.gamma = gamma;
  s.C = c;
  s.eps = eps;
  s.cache_size = cache_mb;
  s.shrinking = 1;
  s.probability = probability ? 1 : 0;
  s.nr_weight = 0;
  return s;
}

void check(const svm_problem& prob, const svm_parameter& param, const char* who) {
  if (const char* e = svm_check_parameter(&prob, &param))
    throw std::invalid_argument(std::string(who) + ": " + e);
}

}  // namespace

struct SvmModel::Impl {
  std::unique_ptr<Problem> problem;  // libsvm's model points into the training vectors
  svm_model* model = nullptr;
  double sign = 1;    // +1 when libsvm's first label is 1
  int one_index = 0;  // position of label 1 in libsvm's probability output
  bool probability = false;
  // The fast path of prediction. libsvm evaluates k(x, sv) one support vector at a time over
  // its sparse nodes; here the support vectors are dense, packed in panels of kPanel (panel p
  // holds feature k of its support vectors at p * kPanel * d + k * kPanel + b, the last panel
  // padded with zeros), and the kernel row of x is computed a panel at a time with libsvm's
  // arithmetic: the squared differences (x_k - sv_k)^2 summed in feature order, then
  // exp(-gamma * sum). That row is then handed to `twin`, a shallow copy of the model with
  // libsvm's precomputed kernel whose support vector j is the serial number j + 1, so that
  // libsvm's own code forms the decision value (coefficients, rho) and Platt's probability from
  // it: the same doubles as svm_predict_*.
  std::vector<double> packed;
  Eigen::Index svs = 0, features = 0;
  double gamma = 0;
  std::vector<svm_node> serial;  // support vector j: {0, j + 1}, {-1, 0}
  std::vector<svm_node*> serial_sv;
  svm_model twin{};
  void prepare_fast_path(Eigen::Index d);
  std::vector<svm_node> kernel_query(const Eigen::VectorXd& x) const;
  ~Impl() {
    if (model) svm_free_and_destroy_model(&model);
  }
};

// The fast path's matrices and twin model of a trained model.
void SvmModel::Impl::prepare_fast_path(Eigen::Index d) {
  const int l = model->l;
  gamma = model->param.gamma;
  svs = l, features = d;
  const Eigen::Index panels = (l + kPanel - 1) / kPanel;
  packed.assign(static_cast<std::size_t>(panels * kPanel * d), 0.0);
  for (int j = 0; j < l; ++j)
    for (const svm_node* n = model->SV[j]; n->index != -1; ++n)  // every index 1..d is there
      packed[static_cast<std::size_t>((j / kPanel) * kPanel * d + (n->index - 1) * kPanel +
                                      j % kPanel)] = n->value;
  serial.resize(2 * static_cast<std::size_t>(l));
  serial_sv.resize(static_cast<std::size_t>(l));
  for (int j = 0; j < l; ++j) {
    serial[2 * static_cast<std::size_t>(j)] = {0, static_cast<double>(j + 1)};
    serial[2 * static_cast<std::size_t>(j) + 1] = {-1, 0.0};
    serial_sv[static_cast<std::size_t>(j)] = &serial[2 * static_cast<std::size_t>(j)];
  }
  twin = *model;
  twin.param.kernel_type = PRECOMPUTED;
  twin.SV = serial_sv.data();
}

namespace {

// The squared distances from x to the kPanel support vectors of one packed panel, each summed
// in feature order as libsvm's Kernel::k_function sums it (the same operations in the same
// order, no fused multiply-add: this library is compiled with -ffp-contract=off), so that the
// vector width does not change a bit. kLanes doubles per vector, kPanelVectors vectors of
// running sums: enough independent additions per feature to hide their latency. Cloned for
// AVX2 where the CPU has it (the default clone does the same in pairs of SSE2 registers).
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
__attribute__((target_clones("avx2", "default"))) void panel_distances(const double* panel,
                                                                       const double* x,
                                                                       Eigen::Index d,
                                                                       double* out) {
  Lanes sum[kPanelVectors] = {};
  for (Eigen::Index k = 0; k < d; ++k) {
    const double* s = panel + k * kPanel;
    for (int b = 0; b < kPanelVectors; ++b) {
      Lanes v;
      std::memcpy(&v, s + std::ptrdiff_t{kLanes} * b, sizeof v);
      const Lanes t = x[k] - v;
      sum[b] += t * t;
    }
  }
  std::memcpy(out, sum, sizeof sum);
}

}  // namespace

// libsvm's query of the twin model for x: node j + 1 holds k(x, sv_j) as libsvm's
// Kernel::k_function computes the RBF kernel, bit for bit.
std::vector<svm_node> SvmModel::Impl::kernel_query(const Eigen::VectorXd& x) const {
  if (x.size() != features)
    throw std::invalid_argument("SvmModel: " + std::to_string(x.size()) +
                                " features; the model was trained on " + std::to_string(features));
  std::vector<svm_node> q(static_cast<std::size_t>(svs) + 2);
  q.front() = {0, 0.0};
  q.back() = {-1, 0.0};
  double sum[kPanel];
  for (Eigen::Index j0 = 0; j0 < svs; j0 += kPanel) {
    panel_distances(packed.data() + j0 * features, x.data(), features, sum);
    for (Eigen::Index b = 0; b < std::min(kPanel, svs - j0); ++b)
      q[static_cast<std::size_t>(j0 + b) + 1] = {static_cast<int>(j0 + b) + 1,
                                                 std::exp(-gamma * sum[b])};
  }
  return q;
}

SvmModel::SvmModel() = default;
SvmModel::~SvmModel() = default;
SvmModel::SvmModel(SvmModel&&) noexcept = default;
SvmModel& SvmModel::operator=(SvmModel&&) noexcept = default;

double SvmModel::decision(const Eigen::VectorXd& x) const {
  if (!impl_) throw std::logic_error("SvmModel::decision on an untrained model");
  const auto q = impl_->kernel_query(x);
  double dec = 0;
  svm_predict_values(&impl_->twin, q.data(), &dec);
  return impl_->sign * dec;
}

double SvmModel::probability(const Eigen::VectorXd& x) const {
  if (!impl_) throw std::logic_error("SvmModel::probability on an untrained model");
  if (!impl_->probability) return NAN;
  const auto q = impl_->kernel_query(x);
  double p[2] = {0, 0};
  svm_predict_probability(&impl_->twin, q.data(), p);
  return p[impl_->one_index];
}

Eigen::VectorXd SvmModel::probabilities(const Eigen::MatrixXd& x) const {
  Eigen::VectorXd p(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) p(i) = probability(x.row(i).transpose());
  return p;
}

double SvmModel::libsvm_decision(const Eigen::VectorXd& x) const {
  if (!impl_) throw std::logic_error("SvmModel::libsvm_decision on an untrained model");
  const auto v = nodes(x);
  double dec = 0;
  svm_predict_values(impl_->model, v.data(), &dec);
  return impl_->sign * dec;
}

double SvmModel::libsvm_probability(const Eigen::VectorXd& x) const {
  if (!impl_) throw std::logic_error("SvmModel::libsvm_probability on an untrained model");
  if (!impl_->probability) return NAN;
  const auto v = nodes(x);
  double p[2] = {0, 0};
  svm_predict_probability(impl_->model, v.data(), p);
  return p[impl_->one_index];
}

double SvmModel::platt_slope() const {
  if (!impl_) throw std::logic_error("SvmModel::platt_slope on an untrained model");
  return impl_->probability && impl_->model->probA ? impl_->model->probA[0] : NAN;
}

int SvmModel::support_vectors() const { return impl_ ? impl_->model->l : 0; }

SvmModel train_svm(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                   const SvmParams& params) {
  svm_set_print_string_function(&quiet);
  auto impl = std::make_unique<SvmModel::Impl>();
  impl->problem = make_problem(x, labels, "train_svm");
  const svm_parameter param =
      make_param(params.c, params.gamma, params.probability, params.eps, params.cache_mb);
  check(impl->problem->prob, param, "train_svm");
  std::srand(static_cast<unsigned>(params.seed));  // deliberate-seed: libsvm draws from rand()
  impl->model = svm_train(&impl->problem->prob, &param);
  int order[2] = {0, 0};
  svm_get_labels(impl->model, order);
  impl->sign = order[0] == 1 ? 1.0 : -1.0;
  impl->one_index = order[0] == 1 ? 0 : 1;
  impl->probability = params.probability;
  impl->prepare_fast_path(x.cols());
  SvmModel m;
  m.impl_ = std::move(impl);
  return m;
}

SvmGridResult grid_search_svm(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                              const SvmGridParams& params) {
  svm_set_print_string_function(&quiet);
  const auto problem = make_problem(x, labels, "grid_search_svm");
  if (params.folds < 2 || params.folds > problem->prob.l)
    throw std::invalid_argument("grid_search_svm: folds = " + std::to_string(params.folds) +
                                " (must be in [2, samples = " + std::to_string(problem->prob.l) +
                                "])");
  // Every C of one gamma shares the kernel matrix: it is computed once per gamma (from the
  // distances, computed once) and handed to libsvm as a precomputed kernel, instead of libsvm
  // evaluating kernel rows over the features in every fold of every C. The solver sees the
  // values it would have computed itself; only the held-out predictions differ in rounding
  // (libsvm predicts with sum (x_k - y_k)^2 rather than the training form), which changes a
  // predicted label only for a decision value within ~1e-15 of 0. Above kMaxPrecomputed samples
  // (the matrix's memory, 24 n^2 bytes) or when switched off, libsvm computes the RBF kernel.
  constexpr int kMaxPrecomputed = 8000;  // 1.5 GB at most
  const std::size_t nc = params.log2_c.size(), ng = params.log2_gamma.size();
  std::vector<SvmGridPoint> grid(nc * ng);
  std::vector<double> target(static_cast<std::size_t>(problem->prob.l));
  const bool precompute = params.precomputed_kernel && problem->prob.l <= kMaxPrecomputed;
  const Eigen::MatrixXd d = precompute ? libsvm_rbf_distances(*problem) : Eigen::MatrixXd();
  for (std::size_t ig = 0; ig < ng; ++ig) {
    const double gamma = std::exp2(params.log2_gamma[ig]);
    const auto pre = precompute ? precomputed_problem(*problem, d, gamma) : nullptr;
    const svm_problem& prob = pre ? pre->prob : problem->prob;
    for (std::size_t ic = 0; ic < nc; ++ic) {
      svm_parameter param = make_param(std::exp2(params.log2_c[ic]), gamma, false, 1e-3, 100);
      check(problem->prob, param, "grid_search_svm");  // C and gamma, as the RBF they stand for
      if (pre) param.kernel_type = PRECOMPUTED;
      std::srand(static_cast<unsigned>(params.seed));  // deliberate-seed: libsvm draws from rand()
      svm_cross_validation(&prob, &param, params.folds, target.data());
      int right = 0;
      for (std::size_t i = 0; i < target.size(); ++i) right += target[i] == problem->y[i];
      grid[ic * ng + ig] = {param.C, gamma, static_cast<double>(right) / target.size()};
    }
  }
  SvmGridResult out;
  out.grid = std::move(grid);
  for (const SvmGridPoint& g : out.grid)
    if (&g == &out.grid.front() || g.accuracy > out.accuracy)
      out.c = g.c, out.gamma = g.gamma, out.accuracy = g.accuracy;
  return out;
}

}  // namespace tabletop::learn
