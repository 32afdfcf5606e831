// The ADMM lasso against its optimality conditions, and the z-score normalizer.
#include "bls/sparse_autoencoder.hpp"

#include <catch2/catch.hpp>

#include "bls/normalizer.hpp"
#include "bls_test_data.hpp"
#include "common/random.hpp"

TEST_CASE("ADMM lasso meets the lasso optimality conditions") {
  // x minimizes 0.5 |A x - b|^2 + mu |x|_1 iff g = A^T (A x - b) satisfies g_i = -mu sign(x_i) where x_i != 0
  // and |g_i| <= mu where x_i = 0.
  common::Random rng(61);
  const Eigen::MatrixXd A = bls_test::gaussian(40, 15, rng);
  const Eigen::MatrixXd B = bls_test::gaussian(40, 3, rng);
  const double mu = 2.0;
  const Eigen::MatrixXd X = bls::lassoAdmm(A, B, mu, 3000);
  const Eigen::MatrixXd G = A.transpose() * (A * X - B);
  int zeros = 0;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      if (X(i, j) != 0.0) {
        CHECK(G(i, j) == Approx(-mu * (X(i, j) > 0 ? 1.0 : -1.0)).margin(1e-6));
      } else {
        ++zeros;
        CHECK(std::abs(G(i, j)) <= mu + 1e-6);
      }
    }
  CHECK(zeros > 0);  // mu = 2 is large enough to zero some coefficients: the l1 term is active
  // mu = 0 is plain least squares.
  const Eigen::MatrixXd X0 = bls::lassoAdmm(A, B, 0.0, 3000);
  CHECK((X0 - A.colPivHouseholderQr().solve(B)).norm() <= 1e-8 * X0.norm());
}

TEST_CASE("z-score normalizer maps training inputs to zero mean and unit variance") {
  common::Random rng(62);
  Eigen::MatrixXd X = bls_test::gaussian(50, 4, rng);
  X.col(0) = X.col(0) * 30.0 + Eigen::VectorXd::Constant(50, 5.0);  // newtons next to newton-metres
  X.col(3).setConstant(2.5);                                        // a constant input
  const bls::ZScore z = bls::ZScore::fit(X);
  Eigen::MatrixXd Z(50, 4);
  for (Eigen::Index i = 0; i < 50; ++i) {
    Eigen::VectorXd out(4);
    z.apply(X.row(i), out);
    Z.row(i) = out.transpose();
  }
  for (Eigen::Index j = 0; j < 3; ++j) {
    CHECK(std::abs(Z.col(j).mean()) <= 1e-12);
    CHECK(std::sqrt(Z.col(j).squaredNorm() / 50.0) == Approx(1.0).epsilon(1e-12));
  }
  CHECK(z.scale(3) == 1.0);  // not 0: a constant input is centred, not divided by zero
  CHECK(Z.col(3).cwiseAbs().maxCoeff() == 0.0);
}
