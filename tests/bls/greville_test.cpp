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

// Builds A+ row by row from an empty matrix, carrying W = A+ Y.
Grown growByRows(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double tol = 1e-8) {
  Grown g{bls::GrevilleState(Eigen::MatrixXd(0, A.cols()), Eigen::MatrixXd(A.cols(), 0)),
          Eigen::MatrixXd::Zero(A.cols(), Y.cols()), 0};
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

}  // namespace

TEST_CASE("greville row updates give the Moore-Penrose inverse in tall and wide cases") {
  common::Random rng(21);
  for (const auto& shape : {std::pair<int, int>{80, 25}, std::pair<int, int>{12, 40}}) {
    const Eigen::MatrixXd A = bls_test::gaussian(shape.first, shape.second, rng);
    const Eigen::MatrixXd Y = bls_test::gaussian(shape.first, 2, rng);
    const Grown g = growByRows(A, Y);
    INFO("shape " << shape.first << " x " << shape.second);
    CHECK(g.new_directions == std::min(shape.first, shape.second));  // rank of a Gaussian matrix
    CHECK(g.state.matrix() == A);
    CHECK(bls_test::penroseResidual(A, g.state.pseudoInverse()) <= 1e-11);
    CHECK(bls_test::relativeError(g.state.pseudoInverse(), codPinv(A)) <= 1e-10);
    CHECK(bls_test::relativeError(g.W, codPinv(A) * Y) <= 1e-10);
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
  CHECK(g.state.pseudoInverse().allFinite());
  CHECK(g.W.allFinite());
  CHECK(bls_test::penroseResidual(A, g.state.pseudoInverse()) <= 1e-9);
  CHECK(bls_test::relativeError(g.state.pseudoInverse(), codPinv(A)) <= 1e-9);
  // W = A+ Y: the least-squares fit of inconsistent duplicate targets is their minimum-norm average.
  CHECK(bls_test::relativeError(g.W, codPinv(A) * Y) <= 1e-9);
}

TEST_CASE("greville takes the in-span branch by tolerance not by exact zero") {
  common::Random rng(23);
  const Eigen::MatrixXd A = bls_test::gaussian(30, 8, rng);  // full column rank: every later row is in span
  const Eigen::MatrixXd Y = bls_test::gaussian(30, 1, rng);
  // After 8 rows, c = a - d^T A is rounding noise (~1e-16 |a|), never exactly zero: an `== 0` test would take
  // c+ = c / |c|^2 and blow A+ up by ~1e16.
  const Grown g = growByRows(A, Y);
  CHECK(g.new_directions == 8);
  CHECK(g.state.pseudoInverse().cwiseAbs().maxCoeff() < 10.0);
  CHECK(bls_test::penroseResidual(A, g.state.pseudoInverse()) <= 1e-11);
}

TEST_CASE("greville column updates match the pseudo-inverse of the widened matrix") {
  common::Random rng(24);
  const Eigen::MatrixXd A = bls_test::gaussian(40, 10, rng);
  const Eigen::MatrixXd Y = bls_test::gaussian(40, 2, rng);
  Eigen::MatrixXd H = bls_test::gaussian(40, 5, rng);
  H.col(2) = A.col(3) - 2.0 * A.col(7);  // in the column space of A: the c = 0 branch
  H.col(4) = H.col(0);                   // duplicates a new column
  bls::GrevilleState state(A, codPinv(A));
  Eigen::MatrixXd W = codPinv(A) * Y;
  int new_directions = 0;
  for (Eigen::Index j = 0; j < H.cols(); ++j) new_directions += state.appendColumn(H.col(j), Y, W, 1e-8) ? 1 : 0;
  CHECK(new_directions == 3);
  Eigen::MatrixXd AH(40, 15);
  AH << A, H;
  CHECK(state.matrix() == AH);
  CHECK(bls_test::penroseResidual(AH, state.pseudoInverse()) <= 1e-10);
  CHECK(bls_test::relativeError(state.pseudoInverse(), codPinv(AH)) <= 1e-10);
  CHECK(bls_test::relativeError(W, codPinv(AH) * Y) <= 1e-10);
  // Rows still append after the widening.
  const Eigen::MatrixXd extra = bls_test::gaussian(3, 15, rng);
  const Eigen::MatrixXd extra_y = bls_test::gaussian(3, 2, rng);
  for (Eigen::Index i = 0; i < 3; ++i) state.appendRow(extra.row(i).transpose(), extra_y.row(i), W, 1e-8);
  Eigen::MatrixXd all(43, 15), all_y(43, 2);
  all << AH, extra;
  all_y << Y, extra_y;
  CHECK(bls_test::penroseResidual(all, state.pseudoInverse()) <= 1e-10);
  CHECK(bls_test::relativeError(W, codPinv(all) * all_y) <= 1e-10);
}
