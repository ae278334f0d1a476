#pragma once
// Dense kernels of the GP algebra on OpenBLAS/LAPACK (runtime-dispatched SIMD); the O(n^3) steps
// dominate every GP fit, so they go to the tuned library rather than Eigen's portable code.
#include <Eigen/Core>

namespace tabletop::gp {

/// Lower Cholesky factor in place (upper triangle zeroed). False when A is not positive definite.
bool cholesky_lower(Eigen::MatrixXd& a);
/// B <- L^-1 B for lower-triangular L.
void solve_lower(const Eigen::MatrixXd& l, Eigen::MatrixXd& b);
/// B <- L^-T B for lower-triangular L.
void solve_lower_transposed(const Eigen::MatrixXd& l, Eigen::MatrixXd& b);
/// A^-1 from the lower Cholesky factor L of A (LAPACK potri: 2n^3/3 flops).
Eigen::MatrixXd inverse_from_cholesky(const Eigen::MatrixXd& l);
/// L^-1 for lower-triangular L (LAPACK trtri: n^3/3 flops), lower triangle (upper zero).
Eigen::MatrixXd inverse_lower(const Eigen::MatrixXd& l);
/// C <- op(A) op(B) on blocks (BLAS gemm with the blocks' leading dimensions), op transposing
/// when asked; C must have the product's shape.
void multiply_into(const Eigen::Ref<const Eigen::MatrixXd>& a, bool transpose_a,
                   const Eigen::Ref<const Eigen::MatrixXd>& b, bool transpose_b,
                   Eigen::Ref<Eigen::MatrixXd> c);
/// A x for symmetric A, reading its lower triangle (BLAS symv).
Eigen::VectorXd symmetric_times(const Eigen::MatrixXd& a, const Eigen::VectorXd& x);
/// op(A) op(B), op transposing when asked (BLAS gemm); inner dimensions must agree.
Eigen::MatrixXd multiply(const Eigen::MatrixXd& a, bool transpose_a, const Eigen::MatrixXd& b,
                         bool transpose_b);
/// A^T A (symmetric, both triangles filled).
Eigen::MatrixXd gram(const Eigen::MatrixXd& a);
/// One BLAS thread per caller: trials run in parallel, each single-threaded, so results do not
/// depend on --jobs; also keeps large matrices in the heap. Call once before any GP work.
void use_single_threaded_blas();
/// OpenBLAS's build/configuration string (for the manifest).
const char* blas_config();

}  // namespace tabletop::gp
