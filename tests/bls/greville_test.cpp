// Greville's row and column updates of the pseudo-inverse (paper eq. 17-20) against batch decompositions.
#include "bls/greville.hpp"

#include <catch2/catch.hpp>

#include "bls_test_data.hpp"
#include "common/random.hpp"
#include "penrose.hpp"

namespace {

struct Grown {
  bls::GrevilleState state;
  Eigen::MatrixXd W;
  int new_directions = 0;
};

// Folds A in row by row from an empty matrix, carrying W = A+ Y.
Grown growByRows(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double tol = 1e-8) {
  Grown g{bls::GrevilleState(A.cols()), Eigen::MatrixXd::Zero(A.cols(), Y.cols()), 0};
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    g.new_directions += g.state.appendRow(A.row(i).transpose(), Y.row(i), g.W, tol) ? 1 : 0;
  return g;
}

Eigen::MatrixXd codPinv(const Eigen::MatrixXd& A) {
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(1e-10);
  cod.compute(A);
  return cod.pseudoInverse();
}

Eigen::Index codRank(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return 0;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(1e-10);
  cod.compute(A);
  return cod.rank();
}

// The state is the pseudo-inverse's: P = A+ A and G = A+ A+^T. (Their product G A^T is A+ in exact arithmetic,
// but rebuilding A+ that way multiplies G's rounding by kappa(A)^2: checked on G itself.)
void checkState(const Grown& g, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double tol) {
  const Eigen::MatrixXd pinv = codPinv(A);
  CHECK(bls_test::relativeError(g.W, pinv * Y) <= tol);
  CHECK((g.state.pinvTimesA() - pinv * A).norm() <= tol * std::max(1.0, (pinv * A).norm()));
  CHECK(bls_test::relativeError(g.state.pinvGram(), pinv * pinv.transpose()) <= tol);
}

}  // namespace

TEST_CASE("greville row updates give the Moore-Penrose inverse in tall and wide cases") {
  common::Random rng(21);
  for (const auto& shape : {std::pair<int, int>{80, 25}, std::pair<int, int>{12, 40}}) {
    const Eigen::MatrixXd A = bls_test::gaussian(shape.first, shape.second, rng);
    const Eigen::MatrixXd Y = bls_test::gaussian(shape.first, 2, rng);
    const Grown g = growByRows(A, Y);
    INFO("shape " << shape.first << " x " << shape.second);
    CHECK(g.new_directions == std::min(shape.first, shape.second));  // rank of a Gaussian matrix
    checkState(g, A, Y, 1e-10);
  }
}

TEST_CASE("greville keeps duplicated collinear and zero rows finite and exact") {
  common::Random rng(22);
  const Eigen::MatrixXd basis = bls_test::gaussian(3, 10, rng);  // rank 3 row space
  Eigen::MatrixXd A(9, 10);
  A.row(0) = basis.row(0);
  A.row(1) = basis.row(0);                        // duplicate
  A.row(2) = -3.0 * basis.row(0);                 // collinear
  A.row(3) = basis.row(1);
  A.row(4).setZero();                             // zero row
  A.row(5) = 0.5 * basis.row(0) - 2.0 * basis.row(1);
  A.row(6) = basis.row(2);
  A.row(7) = basis.row(2) * 1e6;                  // collinear at a different scale
  A.row(8) = basis.row(0) + basis.row(1) + basis.row(2);
  const Eigen::MatrixXd Y = bls_test::gaussian(9, 2, rng);
  const Grown g = growByRows(A, Y);
  CHECK(g.new_directions == 3);
  CHECK(g.state.pinvGram().allFinite());
  CHECK(g.W.allFinite());
  // W = A+ Y: the least-squares fit of inconsistent duplicate targets is their minimum-norm average.
  checkState(g, A, Y, 1e-9);
}

TEST_CASE("greville after any sequence of rows equals the batch pseudo-inverse solution, branch by rank") {
  // Property: rows drawn at random as new directions, combinations of earlier rows, rescaled copies or zeros,
  // in tall and wide shapes; after every row W matches the batch solve and the branch taken is the rank test's.
  common::Random rng(25);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index k = 4 + rng.uniformInt(0, 12), n = 3 + rng.uniformInt(0, 30), q = 1 + rng.uniformInt(0, 2);
    Eigen::MatrixXd A(0, k), Y(0, q);
    Grown g{bls::GrevilleState(k), Eigen::MatrixXd::Zero(k, q), 0};
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::RowVectorXd a;
      const double kind = rng.uniform();
      if (A.rows() == 0 || kind < 0.4) {
        a = bls_test::gaussian(1, k, rng);
      } else if (kind < 0.8) {
        a = bls_test::gaussian(1, A.rows(), rng) * A;  // in the row space
      } else if (kind < 0.95) {
        a = A.row(rng.uniformInt(0, static_cast<int>(A.rows()) - 1)) * rng.uniform(-100.0, 100.0);
      } else {
        a = Eigen::RowVectorXd::Zero(k);
      }
      const Eigen::Index rank_before = codRank(A);
      A.conservativeResize(A.rows() + 1, Eigen::NoChange);
      A.row(A.rows() - 1) = a;
      Y.conservativeResize(Y.rows() + 1, Eigen::NoChange);
      Y.row(Y.rows() - 1) = bls_test::gaussian(1, q, rng);
      const bool grew = codRank(A) > rank_before;
      INFO("trial " << trial << " row " << i << " of " << n << ", k " << k);
      CHECK(g.state.appendRow(a.transpose(), Y.row(i), g.W, 1e-8) == grew);
      const Eigen::MatrixXd batch = codPinv(A) * Y;
      CHECK((g.W - batch).norm() <= 1e-9 * std::max(1.0, batch.norm()));
    }
    checkState(g, A, Y, 1e-9);
  }
}

TEST_CASE("greville takes the in-span branch by tolerance not by exact zero") {
  common::Random rng(23);
  const Eigen::MatrixXd A = bls_test::gaussian(30, 8, rng);  // full column rank: every later row is in span
  const Eigen::MatrixXd Y = bls_test::gaussian(30, 1, rng);
  // After 8 rows, c = a (I - P) is rounding noise (~1e-16 |a|), never exactly zero: an `== 0` test would take
  // c+ = c / |c|^2 and blow the weights up by ~1e16.
  const Grown g = growByRows(A, Y);
  CHECK(g.new_directions == 8);
  CHECK(g.state.pinvGram().cwiseAbs().maxCoeff() < 10.0);
  checkState(g, A, Y, 1e-11);
}

TEST_CASE("greville column updates match the pseudo-inverse of the widened matrix") {
  common::Random rng(24);
  const Eigen::MatrixXd A0 = bls_test::gaussian(40, 10, rng);
  const Eigen::MatrixXd Y = bls_test::gaussian(40, 2, rng);
  Eigen::MatrixXd H = bls_test::gaussian(40, 5, rng);
  H.col(2) = A0.col(3) - 2.0 * A0.col(7);  // in the column space of A: the c = 0 branch
  H.col(4) = H.col(0);                     // duplicates a new column
  Eigen::MatrixXd A = A0, A_pinv = codPinv(A0);
  Eigen::MatrixXd W = codPinv(A0) * Y;
  int new_directions = 0;
  for (Eigen::Index j = 0; j < H.cols(); ++j) new_directions += bls::appendColumn(A, A_pinv, H.col(j), Y, W, 1e-8) ? 1 : 0;
  CHECK(new_directions == 3);
  Eigen::MatrixXd AH(40, 15);
  AH << A0, H;
  CHECK(A == AH);
  CHECK(bls_test::penroseResidual(AH, A_pinv) <= 1e-10);
  CHECK(bls_test::relativeError(A_pinv, codPinv(AH)) <= 1e-10);
  CHECK(bls_test::relativeError(W, codPinv(AH) * Y) <= 1e-10);
  // Rows still append after the widening, through the compact state.
  Grown g{bls::GrevilleState::fromPseudoInverse(AH, A_pinv), W, 0};
  const Eigen::MatrixXd extra = bls_test::gaussian(3, 15, rng);
  const Eigen::MatrixXd extra_y = bls_test::gaussian(3, 2, rng);
  for (Eigen::Index i = 0; i < 3; ++i) g.state.appendRow(extra.row(i).transpose(), extra_y.row(i), g.W, 1e-8);
  Eigen::MatrixXd all(43, 15), all_y(43, 2);
  all << AH, extra;
  all_y << Y, extra_y;
  checkState(g, all, all_y, 1e-10);
}

TEST_CASE("greville on P and G is the explicit A, A+ recursion, also for rows it takes as in span by tolerance") {
  // The reference keeps A and A+ and applies eq. 17-20 literally (with the same re-projection). A coarse
  // tolerance puts rows with a sizeable c on the second branch, where P = A+ A stops being a projector: the
  // k x k state must still follow the explicit recursion row for row.
  common::Random rng(26);
  for (const double tol : {1e-8, 0.05, 0.3}) {
    const Eigen::Index k = 12, n = 40;
    const Eigen::MatrixXd basis = bls_test::gaussian(6, k, rng);
    Eigen::MatrixXd A(0, k), A_pinv(k, 0);
    Eigen::MatrixXd W_ref = Eigen::MatrixXd::Zero(k, 2);
    Grown g{bls::GrevilleState(k), Eigen::MatrixXd::Zero(k, 2), 0};
    for (Eigen::Index i = 0; i < n; ++i) {
      // Mostly near the span of a 6-D basis, so that c is small but not zero.
      const Eigen::VectorXd a =
          (bls_test::gaussian(1, 6, rng) * basis + 0.1 * rng.uniform() * bls_test::gaussian(1, k, rng)).transpose();
      const Eigen::RowVectorXd y = bls_test::gaussian(1, 2, rng);
      Eigen::VectorXd d = A_pinv.transpose() * a;
      Eigen::VectorXd c = a - A.transpose() * d;
      if (c.squaredNorm() < 0.25 * a.squaredNorm() && A.rows() > 0) {
        const Eigen::VectorXd e = A_pinv.transpose() * c;
        d += e;
        c -= A.transpose() * e;
      }
      const bool new_direction = c.squaredNorm() > tol * tol * a.squaredNorm();
      const Eigen::VectorXd b = new_direction ? Eigen::VectorXd(c / c.squaredNorm())
                                              : Eigen::VectorXd(A_pinv * d / (1.0 + d.squaredNorm()));
      A_pinv -= b * d.transpose();
      A_pinv.conservativeResize(Eigen::NoChange, A_pinv.cols() + 1);
      A_pinv.col(A_pinv.cols() - 1) = b;
      A.conservativeResize(A.rows() + 1, Eigen::NoChange);
      A.row(A.rows() - 1) = a.transpose();
      W_ref += b * (y - a.transpose() * W_ref);
      INFO("tol " << tol << " row " << i);
      CHECK(g.state.appendRow(a, y, g.W, tol) == new_direction);
      CHECK((g.W - W_ref).norm() <= 1e-10 * std::max(1.0, W_ref.norm()));
    }
    CHECK((g.state.pinvTimesA() - A_pinv * A).norm() <= 1e-10 * (A_pinv * A).norm());
    CHECK(bls_test::relativeError(g.state.pinvGram(), A_pinv * A_pinv.transpose()) <= 1e-10);
  }
}
