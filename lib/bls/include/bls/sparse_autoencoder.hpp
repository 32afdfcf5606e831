#pragma once
// The original BLS's sparse autoencoder: fine-tunes random feature weights by a lasso fit, solved by ADMM.
#include <Eigen/Core>

namespace bls {

/// Solves min_x 0.5 |A x - B|_F^2 + mu |x|_1 (element-wise l1) by ADMM with penalty rho = 1:
///   x_{k+1} = (A^T A + I)^-1 (A^T B + o_k - u_k)
///   o_{k+1} = shrink_mu(x_{k+1} + u_k),   shrink_mu(v) = sign(v) max(|v| - mu, 0)
///   u_{k+1} = u_k + x_{k+1} - o_{k+1}
/// and returns the sparse iterate o. A^T A + I is factored once (Cholesky). A is N x n, B is N x p.
Eigen::MatrixXd lassoAdmm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double mu, int iterations);

}  // namespace bls
