#include "tabletop/gp/linalg.hpp"

#include <malloc.h>

#include <algorithm>
#include <stdexcept>

extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc);
void dtrtri_(const char* uplo, const char* diag, const int* n, double* a, const int* lda,
             int* info);
void dpotri_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dsymv_(const char* uplo, const int* n, const double* alpha, const double* a, const int* lda,
            const double* x, const int* incx, const double* beta, double* y, const int* incy);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
void openblas_set_num_threads(int num_threads);
char* openblas_get_config(void);
}

namespace tabletop::gp {

bool cholesky_lower(Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  if (n == 0) return true;
  int info = 0;
  dpotrf_("L", &n, a.data(), &n, &info);
  a.triangularView<Eigen::StrictlyUpper>().setZero();
  return info == 0;
}

void solve_lower(const Eigen::MatrixXd& l, Eigen::MatrixXd& b) {
  const int m = static_cast<int>(b.rows()), n = static_cast<int>(b.cols());
  if (m == 0 || n == 0) return;
  const double one = 1.0;
  const int lda = static_cast<int>(l.rows());
  dtrsm_("L", "L", "N", "N", &m, &n, &one, l.data(), &lda, b.data(), &m);
}

void solve_lower_transposed(const Eigen::MatrixXd& l, Eigen::MatrixXd& b) {
  const int m = static_cast<int>(b.rows()), n = static_cast<int>(b.cols());
  if (m == 0 || n == 0) return;
  const double one = 1.0;
  const int lda = static_cast<int>(l.rows());
  dtrsm_("L", "L", "T", "N", &m, &n, &one, l.data(), &lda, b.data(), &m);
}

Eigen::VectorXd symmetric_times(const Eigen::MatrixXd& a, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  if (n == 0) return y;
  const double one = 1.0, zero = 0.0;
  const int inc = 1;
  dsymv_("L", &n, &one, a.data(), &n, x.data(), &inc, &zero, y.data(), &inc);
  return y;
}

Eigen::MatrixXd gram(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.cols()), k = static_cast<int>(a.rows());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  if (n == 0) return c;
  const double one = 1.0, zero = 0.0;
  const int lda = std::max(1, k);
  dsyrk_("L", "T", &n, &k, &one, a.data(), &lda, &zero, c.data(), &n);
  c.triangularView<Eigen::StrictlyUpper>() = c.transpose();
  return c;
}

Eigen::MatrixXd multiply(const Eigen::MatrixXd& a, bool transpose_a, const Eigen::MatrixXd& b,
                         bool transpose_b) {
  Eigen::MatrixXd c(transpose_a ? a.cols() : a.rows(), transpose_b ? b.rows() : b.cols());
  multiply_into(a, transpose_a, b, transpose_b, c);
  return c;
}

Eigen::MatrixXd inverse_from_cholesky(const Eigen::MatrixXd& l) {
  Eigen::MatrixXd inv = l;
  const int n = static_cast<int>(l.rows());
  if (n == 0) return inv;
  int info = 0;
  dpotri_("L", &n, inv.data(), &n, &info);
  inv.triangularView<Eigen::StrictlyUpper>() = inv.transpose();
  return inv;
}

Eigen::MatrixXd inverse_lower(const Eigen::MatrixXd& l) {
  Eigen::MatrixXd inv = l;
  const int n = static_cast<int>(l.rows());
  if (n == 0) return inv;
  int info = 0;
  dtrtri_("L", "N", &n, inv.data(), &n, &info);
  inv.triangularView<Eigen::StrictlyUpper>().setZero();
  if (info != 0) throw std::runtime_error("inverse_lower: the factor is singular");
  return inv;
}

void multiply_into(const Eigen::Ref<const Eigen::MatrixXd>& a, bool transpose_a,
                   const Eigen::Ref<const Eigen::MatrixXd>& b, bool transpose_b,
                   Eigen::Ref<Eigen::MatrixXd> c) {
  const int m = static_cast<int>(transpose_a ? a.cols() : a.rows());
  const int k = static_cast<int>(transpose_a ? a.rows() : a.cols());
  const int n = static_cast<int>(transpose_b ? b.rows() : b.cols());
  if (k != (transpose_b ? b.cols() : b.rows()) || c.rows() != m || c.cols() != n)
    throw std::invalid_argument("multiply_into: shapes do not agree");
  if (m == 0 || n == 0) return;
  if (k == 0) {
    c.setZero();
    return;
  }
  const double one = 1.0, zero = 0.0;
  const int lda = std::max<int>(1, static_cast<int>(a.outerStride()));
  const int ldb = std::max<int>(1, static_cast<int>(b.outerStride()));
  const int ldc = static_cast<int>(c.outerStride());
  dgemm_(transpose_a ? "T" : "N", transpose_b ? "T" : "N", &m, &n, &k, &one, a.data(), &lda,
         b.data(), &ldb, &zero, c.data(), &ldc);
}

void use_single_threaded_blas() {
  openblas_set_num_threads(1);
  // The n x n matrices of a fit (8 MB at n = 1000) are allocated and freed many times per
  // evaluation; served by mmap, each costs page faults that took a quarter of a fit's time.
  // Keeping them in the heap removes that (memory is returned at exit).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

const char* blas_config() { return openblas_get_config(); }

}  // namespace tabletop::gp
