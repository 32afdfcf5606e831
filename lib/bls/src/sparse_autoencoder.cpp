#include "bls/sparse_autoencoder.hpp"

#include <Eigen/Cholesky>

namespace bls {

Eigen::MatrixXd lassoAdmm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double mu, int iterations) {
  const Eigen::Index n = A.cols();
  Eigen::MatrixXd gram = A.transpose() * A;
  gram.diagonal().array() += 1.0;  // rho = 1
  const Eigen::LLT<Eigen::MatrixXd> llt(gram);
  const Eigen::MatrixXd atb = A.transpose() * B;
  Eigen::MatrixXd o = Eigen::MatrixXd::Zero(n, B.cols());
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(n, B.cols());
  Eigen::MatrixXd x(n, B.cols());
  for (int it = 0; it < iterations; ++it) {
    x = llt.solve(atb + o - u);
    const Eigen::ArrayXXd v = (x + u).array();
    o = (v.sign() * (v.abs() - mu).max(0.0)).matrix();
    u += x - o;
  }
  return o;
}

}  // namespace bls
